#include "cli/parse/output_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "cli/parse/usage_error.h"
#include "core/error.h"
#include "core/io/mesh_file.h"

namespace unfurl::cli {

namespace fs = std::filesystem;

namespace {

bool extension_ok(OutputKind kind, const std::string& ext) {
  switch (kind) {
    case OutputKind::mesh: return is_mesh_write_extension(ext);
    case OutputKind::json: return ext == ".json";
    case OutputKind::png: return ext == ".png";
    case OutputKind::csv: return ext == ".csv";
    case OutputKind::pattern: return ext == ".svg" || ext == ".pdf" || ext == ".dxf";
  }
  return false;
}

[[noreturn]] void io_fail(const std::string& where, const std::string& what, int err) {
  throw IoError(error_message(where, what + " (" + std::strerror(err) + ")"));
}

// Writes all of bytes to fd; false with errno set on failure.
bool write_all(int fd, std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    bytes.remove_prefix(static_cast<size_t>(n));
  }
  return true;
}

}  // namespace

std::string output_extensions(OutputKind kind) {
  switch (kind) {
    case OutputKind::mesh: return ".obj, .off, .gltf or .glb";
    case OutputKind::json: return ".json";
    case OutputKind::png: return ".png";
    case OutputKind::csv: return ".csv";
    case OutputKind::pattern: return ".svg, .pdf or .dxf";
  }
  return "";
}

OutputSet::~OutputSet() {
  for (const Entry& e : entries_)
    if (!e.temp.empty()) ::unlink(e.temp.c_str());
}

void OutputSet::declare(const std::string& flag, const std::string& path, OutputKind kind) {
  if (path.empty()) throw UsageError(flag + ": the file name is empty");
  Entry e;
  e.path = path;
  e.key = path;  // "-" stays "-"; a file's key is its normalised path
  e.direct = path == "-";
  std::error_code ec;
  fs::file_status st;
  if (path != "-") {
    st = fs::status(path, ec);
    e.direct = fs::exists(st) && !fs::is_regular_file(st) && !fs::is_directory(st);  // /dev/full, a FIFO
    const fs::path canon = fs::weakly_canonical(fs::absolute(path), ec);
    e.key = ec ? fs::absolute(path).lexically_normal().string() : canon.string();
  }
  for (const Entry& other : entries_) {
    if (other.key != e.key) continue;
    const std::string other_name =
        path == "-" ? std::string("of another option") : std::string("'").append(other.path).append("'");
    throw UsageError(flag + ": '" + path + "' is also the output " + other_name + "; every output needs its own file");
  }
  if (path != "-") {
    const std::string ext = mesh_file_extension(path);
    if (!e.direct && !extension_ok(kind, ext)) {
      const std::string what =
          ext.empty() ? std::string("no extension") : std::string("the extension ").append(ext);
      throw UsageError(flag + ": '" + path + "': " + what + " is not written here (expected " +
                       output_extensions(kind) + ", or - for standard output)");
    }
    const fs::path dir = fs::path(path).parent_path().empty() ? fs::path(".") : fs::path(path).parent_path();
    if (!fs::is_directory(dir, ec)) throw IoError(error_message(path, "cannot write: no directory " + dir.string()));
    if (fs::is_directory(st)) throw IoError(error_message(path, "is a directory"));
  }
  entries_.push_back(std::move(e));
}

OutputSet::Entry& OutputSet::find(const std::string& path) {
  for (Entry& e : entries_)
    if (e.path == path) return e;
  throw std::logic_error("output not declared: " + path);
}

void OutputSet::write(const std::string& path, std::string_view bytes) {
  Entry& e = find(path);
  if (e.written) throw std::logic_error("output written twice: " + path);
  e.written = true;
  if (e.direct) {
    e.pending.assign(bytes);
    return;
  }
  const fs::path p(path);
  const fs::path dir = p.parent_path().empty() ? fs::path(".") : p.parent_path();
  std::string name = ".";
  name.append(p.filename().string()).append(".tmp-XXXXXX");
  std::string templ = (dir / name).string();
  const int fd = ::mkstemp(templ.data());
  if (fd < 0) io_fail(path, "cannot open for writing", errno);
  e.temp = templ;
  // mkstemp makes the file 0600: the output keeps the mode of the file it replaces, or gets the mode
  // a new file of this user would.
  struct stat old {};
  mode_t mode = 0;
  if (::stat(path.c_str(), &old) == 0) {
    mode = old.st_mode & 07777;
  } else {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    mode = 0666 & ~mask;
  }
  (void)::fchmod(fd, mode);
  if (!write_all(fd, bytes)) {
    const int err = errno;
    ::close(fd);
    io_fail(path, "write error", err);
  }
  if (::close(fd) != 0) io_fail(path, "write error", errno);
}

void OutputSet::commit() {
  for (Entry& e : entries_) {
    if (!e.written || !e.direct) continue;
    if (e.path == "-") {
      std::cout.flush();
      std::fflush(stdout);
      if (!write_all(STDOUT_FILENO, e.pending)) io_fail("standard output", "write error", errno);
      continue;
    }
    const int fd = ::open(e.path.c_str(), O_WRONLY | O_TRUNC);
    if (fd < 0) io_fail(e.path, "cannot open for writing", errno);
    if (!write_all(fd, e.pending)) {
      const int err = errno;
      ::close(fd);
      io_fail(e.path, "write error", err);
    }
    if (::close(fd) != 0) io_fail(e.path, "write error", errno);
  }
  for (Entry& e : entries_) {
    if (e.temp.empty()) continue;
    if (std::rename(e.temp.c_str(), e.path.c_str()) != 0) io_fail(e.path, "cannot replace the file", errno);
    e.temp.clear();
  }
}

std::string mesh_output_bytes(const TriMesh& mesh, const std::string& path) {
  return encode_mesh(mesh, path, is_mesh_write_extension(mesh_file_extension(path)) ? "" : ".obj");
}

std::ostream& message_stream(const OutputSet& outputs) { return outputs.uses_stdout() ? std::cerr : std::cout; }

bool OutputSet::uses_stdout() const {
  for (const Entry& e : entries_)
    if (e.path == "-") return true;
  return false;
}

void check_stdout() {
  std::cout.flush();
  errno = 0;
  if (std::fflush(stdout) != 0 || std::ferror(stdout) || !std::cout) {
    const int err = errno ? errno : EIO;
    std::clearerr(stdout);
    std::cout.clear();
    io_fail("standard output", "write error", err);
  }
}

}  // namespace unfurl::cli
