#!/usr/bin/env python3
"""Regenerates the committed seed corpus fuzz/corpus/<format>/ (fuzz/README.md says what is in it).

usage: fuzz/make_corpus.py UNFURL_BINARY   (e.g. build/unfurl; assimp-testmodels must be installed)

Three kinds of seeds: files written by `unfurl sample` / `unfurl flatten` (real, valid), small files from
Debian's assimp-testmodels (real files of other writers, valid and broken; a glTF's external .bin is
embedded as a data URI, since the fuzz targets read no other file), and hand-made broken files that
exercise each declared count (OFF header counts, GLB chunk lengths, glTF byteLength / accessor count).
"""
import base64
import json
import pathlib
import shutil
import struct
import subprocess
import sys
import tempfile

ASSIMP = pathlib.Path("/usr/share/assimp/models")
OUT = pathlib.Path(__file__).resolve().parent / "corpus"

ASSIMP_FILES = {
    "obj": ["OBJ/box.obj", "OBJ/box_UTF16BE.obj", "OBJ/box_without_lineending.obj",
            "OBJ/cube_with_vertexcolors.obj", "OBJ/multiple_spaces.obj", "OBJ/number_formats.obj",
            "OBJ/point_cloud.obj", "OBJ/regr_3429812.obj", "OBJ/testmixed.obj",
            "invalid/malformed.obj", "invalid/malformed2.obj"],
    "off": ["OFF/Cube.off", "OFF/invalid.off", "invalid/OutOfMemory.off"],
    "gltf": ["glTF2/IndexOutOfRange/IndexOutOfRange.gltf", "glTF2/IndexOutOfRange/AllIndicesOutOfRange.gltf",
             "glTF2/RecursiveNodes/RecursiveNodes.gltf", "glTF2/TestNoRootNode/NoScene.gltf",
             "glTF2/TestNoRootNode/SceneWithoutNodes.gltf", "glTF2/SchemaFailures/sceneWrongType.gltf",
             "glTF2/wrongTypes/badUint.gltf", "glTF2/wrongTypes/badArray.gltf",
             "glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_01.gltf",
             "glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_04.gltf",
             "glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_06.gltf",
             "glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_09.gltf",
             "glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_12.gltf"],
    "glb": ["glTF2/BoxBadNormals-glTF-Binary/BoxBadNormals.glb",
            "glTF2/BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb"],
}


def embed_buffers(path):
    """The glTF at path with every external buffer inlined as a base64 data URI (missing ones kept)."""
    doc = json.loads(path.read_text())
    for buf in doc.get("buffers", []):
        uri = buf.get("uri", "")
        src = path.parent / uri
        if uri and not uri.startswith("data:") and src.is_file():
            buf["uri"] = "data:application/octet-stream;base64," + base64.b64encode(src.read_bytes()).decode()
    for img in doc.get("images", []):
        img.pop("uri", None)  # images are never decoded; keep the seeds small
    return json.dumps(doc, separators=(",", ":")).encode()


def glb(doc, bin_bytes=None, length=None):
    """A GLB of a JSON document (padded with spaces) and an optional BIN chunk; length overrides the header."""
    js = json.dumps(doc, separators=(",", ":")).encode()
    js += b" " * (-len(js) % 4)
    body = struct.pack("<II", len(js), 0x4E4F534A) + js
    if bin_bytes is not None:
        body += struct.pack("<II", len(bin_bytes), 0x004E4942) + bin_bytes
    return struct.pack("<4sII", b"glTF", 2, 12 + len(body) if length is None else length) + body


def triangle_doc(byte_length=36, count=3, uri=None):
    buf = {"byteLength": byte_length}
    if uri is not None:
        buf["uri"] = uri
    return {"asset": {"version": "2.0"}, "buffers": [buf],
            "bufferViews": [{"buffer": 0, "byteLength": 36}],
            "accessors": [{"bufferView": 0, "componentType": 5126, "count": count, "type": "VEC3"}],
            "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
            "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}]}


TRIANGLE = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)


def handmade():
    data_uri = "data:application/octet-stream;base64," + base64.b64encode(TRIANGLE).decode()
    return {
        "obj": {
            "triangle.obj": b"v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nf 1/1 2/2 3/3\n",
            "negative_index.obj": b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nf -4 1 2\n",
            "index_out_of_range.obj": b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99999999999\n",
            "quad_crlf.obj": b"v 0 0 0\r\nv 1 0 0\r\nv 1 1 0\r\nv 0 1 0\r\nf 1//1 2//1 3//1 4//1\r\n",
        },
        "off": {
            "triangle.off": b"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
            "huge_counts.off": b"OFF 999999999 999999999 0\n0 0 0\n",
            "huge_corner_count.off": b"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2147483647 0 1 2\n",
            "coff_comments.off": b"COFF # colours\n4 2 5\n0 0 0 1 0 0 1\n1 0 0 0 1 0 1\n1 1 0 0 0 1 1\n"
                                 b"0 1 0 1 1 1 1\n3 0 1 2\n3 0 2 3 255 0 0\n",
        },
        "gltf": {
            "triangle_embedded.gltf": json.dumps(triangle_doc(uri=data_uri)).encode(),
            "huge_count.gltf": json.dumps(triangle_doc(count=2**31 - 1, uri=data_uri)).encode(),
            "zero_byte_length.gltf": json.dumps(triangle_doc(byte_length=0, uri=data_uri)).encode(),
            "zero_filled_accessor.gltf": json.dumps(
                {"asset": {"version": "2.0"},
                 "accessors": [{"componentType": 5126, "count": 16777215, "type": "VEC3"}],
                 "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}]}).encode(),
        },
        "glb": {
            "triangle.glb": glb(triangle_doc(), TRIANGLE + b"\0" * (-len(TRIANGLE) % 4)),
            "zero_byte_length.glb": glb(triangle_doc(byte_length=0), TRIANGLE),
            "huge_count.glb": glb(triangle_doc(count=2**30), TRIANGLE),
            "short_header_length.glb": glb(triangle_doc(), TRIANGLE, length=40),
            "json_only.glb": glb(triangle_doc()),
        },
    }


def main():
    unfurl = pathlib.Path(sys.argv[1]).resolve()
    if OUT.exists():
        shutil.rmtree(OUT)
    for fmt in ASSIMP_FILES:
        (OUT / fmt).mkdir(parents=True)
    with tempfile.TemporaryDirectory() as tmp:
        for fmt in ASSIMP_FILES:
            for surface, grid in (("cone", "6x6"), ("hemisphere", "4x5")):
                out = pathlib.Path(tmp) / f"{surface}.{fmt}"
                subprocess.run([unfurl, "sample", surface, "--grid", grid, "--out", out], check=True)
                shutil.copy(out, OUT / fmt / f"unfurl_{surface}.{fmt}")
        flat = pathlib.Path(tmp) / "flat.obj"
        subprocess.run([unfurl, "flatten", "cone", "--grid", "5x5", "--method", "lscm", "--out", flat],
                       check=True, stdout=subprocess.DEVNULL)
        shutil.copy(flat, OUT / "obj" / "unfurl_flatten_lscm.obj")
    for fmt, files in ASSIMP_FILES.items():
        for rel in files:
            src = ASSIMP / rel
            data = embed_buffers(src) if fmt == "gltf" else src.read_bytes()
            (OUT / fmt / ("assimp_" + src.name)).write_bytes(data)
    for fmt, files in handmade().items():
        for name, data in files.items():
            (OUT / fmt / ("made_" + name)).write_bytes(data)
    total = sum(f.stat().st_size for f in OUT.rglob("*") if f.is_file())
    print(f"corpus: {sum(1 for f in OUT.rglob('*') if f.is_file())} files, {total} bytes")


if __name__ == "__main__":
    main()
