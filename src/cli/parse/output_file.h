#pragma once
/// Every file one `unfurl` run writes, validated together before any work and committed together after
/// all were written: each goes to a temporary file `.NAME.tmp-XXXXXX` beside it and is renamed onto
/// its path only once every output of the run was written and flushed without error, so a failed run
/// never leaves a truncated file nor replaces a good one. `-` is standard output (flushed and checked
/// like a file); a path that exists and is not a regular file (/dev/full, a FIFO) is written in place
/// and needs no extension.
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

#include "core/mesh/tri_mesh.h"

namespace unfurl::cli {

/// What writes an output, which fixes the extensions it may have.
enum class OutputKind {
  mesh,  ///< .obj, .off, .gltf, .glb (standard output: OBJ)
  json,  ///< .json
  png,   ///< .png
  csv,   ///< .csv
  pattern,  ///< .svg, .pdf, .dxf (standard output: SVG)
};

class OutputSet {
 public:
  OutputSet() = default;
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;
  /// Removes the temporary files of a run that did not commit.
  ~OutputSet();

  /// Registers the output `path` given by `flag` (e.g. "--out"). Throws UsageError "<flag>: ..." for
  /// an extension `kind` does not produce, a path already registered (also when spelt differently)
  /// or a second `-`; IoError "<path>: ..." when its directory does not exist.
  void declare(const std::string& flag, const std::string& path, OutputKind kind);

  /// Writes `bytes` for a declared `path`: to its temporary file (kept in memory for standard output
  /// and special files until commit). Throws IoError naming the path on any write error.
  void write(const std::string& path, std::string_view bytes);

  /// Writes standard output and special files, then renames every temporary file onto its path.
  /// Throws IoError naming the output that failed; nothing is renamed when a write failed.
  void commit();

  /// Whether one output is standard output (then messages go to stderr).
  bool uses_stdout() const;

 private:
  struct Entry {
    std::string path;     ///< as given
    std::string key;      ///< the normalised path, to find duplicates
    std::string temp;     ///< temporary file, once written ("" for stdout / special files)
    std::string pending;  ///< bytes for stdout / special files, written at commit
    bool direct = false;  ///< stdout or a special file: no temporary
    bool written = false;
  };
  Entry& find(const std::string& path);
  std::vector<Entry> entries_;
};

/// The bytes of `mesh` for the output `path`: the format of its extension, OBJ for `-` and for
/// special files without one (/dev/stdout).
std::string mesh_output_bytes(const TriMesh& mesh, const std::string& path);

/// Where a command's messages go: standard output, or stderr when an output is standard output.
std::ostream& message_stream(const OutputSet& outputs);

/// The extensions an output of `kind` may have, for messages: ".obj, .off, .gltf or .glb".
std::string output_extensions(OutputKind kind);

/// Flushes standard output and throws IoError "standard output: write error (...)" if any write to
/// it failed (a full disk, a closed pipe): called once at the end of every command.
void check_stdout();

}  // namespace unfurl::cli
