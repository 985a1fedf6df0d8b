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
    "stl": ["STL/triangle.stl", "STL/triangle_with_empty_solid.stl", "STL/triangle_with_two_solids.stl",
            "STL/formatDetection"],
    "ply": ["PLY/cube.ply", "PLY/cube_binary.ply", "PLY/cube_uv.ply", "PLY/float-color.ply",
            "PLY/issue623.ply", "PLY/points.ply"],
}
# Formats `unfurl sample` writes; the STL and PLY seeds of the sampled surfaces are converted from its OFF.
WRITTEN = ["obj", "off", "gltf", "glb"]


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


def read_off_text(text):
    """(vertices, triangles) of an OFF file as `unfurl sample` writes it."""
    words = text.split()
    nv, nf = int(words[1]), int(words[2])
    pos = 4
    V = [tuple(float(w) for w in words[pos + 3 * i:pos + 3 * i + 3]) for i in range(nv)]
    pos += 3 * nv
    F = []
    for _ in range(nf):
        n = int(words[pos])
        F.append(tuple(int(w) for w in words[pos + 1:pos + 1 + n]))
        pos += 1 + n
    return V, F


def stl_binary(V, F, header=b"unfurl seed"):
    out = header.ljust(80, b" ") + struct.pack("<I", len(F))
    for f in F:
        out += struct.pack("<3f", 0, 0, 0) + b"".join(struct.pack("<3f", *V[i]) for i in f) + b"\0\0"
    return out


def stl_ascii(V, F):
    lines = ["solid seed"]
    for f in F:
        lines += ["facet normal 0 0 0", " outer loop"] + [" vertex %r %r %r" % V[i] for i in f] + [" endloop", "endfacet"]
    return ("\n".join(lines + ["endsolid seed"]) + "\n").encode()


def ply(V, F, fmt):
    head = (f"ply\nformat {fmt} 1.0\nelement vertex {len(V)}\nproperty float x\nproperty float y\n"
            f"property float z\nelement face {len(F)}\nproperty list uchar int vertex_indices\nend_header\n").encode()
    if fmt == "ascii":
        body = "".join("%r %r %r\n" % v for v in V) + "".join(f"{len(f)} " + " ".join(map(str, f)) + "\n" for f in F)
        return head + body.encode()
    e = "<" if fmt == "binary_little_endian" else ">"
    body = b"".join(struct.pack(e + "3f", *v) for v in V)
    body += b"".join(struct.pack(e + "B%di" % len(f), len(f), *f) for f in F)
    return head + body


PLY_TRIANGLE_HEAD = ("ply\nformat {fmt} 1.0\nelement vertex {nv}\nproperty float x\nproperty float y\nproperty float z\n"
                     "element face {nf}\nproperty list {ct} int vertex_indices\nend_header\n")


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
        "stl": {
            "triangle_binary.stl": stl_binary([(0, 0, 0), (1, 0, 0), (0, 1, 0)], [(0, 1, 2)]),
            "binary_named_solid.stl": stl_binary([(0, 0, 0), (1, 0, 0), (0, 1, 0)], [(0, 1, 2)], b"solid but binary"),
            "truncated.stl": stl_binary([(0, 0, 0), (1, 0, 0), (0, 1, 0)], [(0, 1, 2), (2, 1, 0)])[:120],
            "huge_count.stl": b"x" * 80 + struct.pack("<I", 2**32 - 1) + TRIANGLE * 2,
            "quad_loop_crlf.stl": b"SOLID q\r\nfacet normal 0 0 1\r\nouter loop\r\nvertex 0 0 0\r\nvertex 1 0 0\r\n"
                                  b"vertex 1 1 0\r\nvertex 0 1 0\r\nendloop\r\nendfacet\r\nendsolid\r\n",
            "degenerate.stl": stl_ascii([(0, 0, 0), (1, 0, 0), (0, 1, 0)], [(0, 1, 2), (1, 1, 2)]),
            "nan.stl": b"solid n\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex nan 0 0\nvertex 0 1 0\n"
                       b"endloop\nendfacet\nendsolid\n",
        },
        "ply": {
            "huge_vertex_count.ply": PLY_TRIANGLE_HEAD.format(fmt="binary_little_endian", nv=2**32 - 1, nf=1,
                                                              ct="uchar").encode() + TRIANGLE,
            "huge_list.ply": PLY_TRIANGLE_HEAD.format(fmt="binary_big_endian", nv=3, nf=1, ct="uint").encode()
                             + struct.pack(">9f", 0, 0, 0, 1, 0, 0, 0, 1, 0) + struct.pack(">I", 2**31) + b"\0" * 8,
            "index_out_of_range.ply": PLY_TRIANGLE_HEAD.format(fmt="ascii", nv=3, nf=1, ct="uchar").encode()
                                      + b"0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n",
            "empty_element.ply": b"ply\nformat ascii 1.0\nelement nothing 999999999999\n"
                                 + PLY_TRIANGLE_HEAD.format(fmt="ascii", nv=3, nf=1, ct="uchar").encode().split(b"\n", 2)[2]
                                 + b"0 0 0\n1 0 0\n0 1 0\n4 0 1 2 0\n",
            "texcoords_and_extras.ply": b"ply\nformat ascii 1.0\ncomment seed\nelement vertex 3\nproperty double x\n"
                                        b"property double y\nproperty double z\nproperty float nx\nproperty float u\n"
                                        b"property float v\nelement face 1\nproperty list uchar uint vertex_index\n"
                                        b"property list uchar float texcoord\nelement edge 1\nproperty int a\n"
                                        b"end_header\n0 0 0 1 0 0\n1 0 0 1 1 0\n0 1 0 1 0 1\n3 0 1 2 2 0.5 0.5\n7\n",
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
        for fmt in WRITTEN:
            for surface, grid in (("cone", "6x6"), ("hemisphere", "4x5")):
                out = pathlib.Path(tmp) / f"{surface}.{fmt}"
                subprocess.run([unfurl, "sample", surface, "--grid", grid, "--out", out], check=True)
                shutil.copy(out, OUT / fmt / f"unfurl_{surface}.{fmt}")
        V, F = read_off_text((OUT / "off" / "unfurl_cone.off").read_text())
        (OUT / "stl" / "unfurl_cone_binary.stl").write_bytes(stl_binary(V, F))
        (OUT / "stl" / "unfurl_cone_ascii.stl").write_bytes(stl_ascii(V, F))
        for fmt in ("ascii", "binary_little_endian", "binary_big_endian"):
            (OUT / "ply" / f"unfurl_cone_{fmt}.ply").write_bytes(ply(V, F, fmt))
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
    for fmt in ("stl", "ply"):  # files without the extension are read by the tests under one
        for f in (OUT / fmt).iterdir():
            if f.suffix.lower() != "." + fmt:
                f.rename(f.with_name(f.name + "." + fmt))
    total = sum(f.stat().st_size for f in OUT.rglob("*") if f.is_file())
    print(f"corpus: {sum(1 for f in OUT.rglob('*') if f.is_file())} files, {total} bytes")


if __name__ == "__main__":
    main()
