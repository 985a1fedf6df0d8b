#pragma once
/// Errors thrown at the public boundaries of Unfurl (DESIGN.md, convention 4).
/// Messages are one line: "<where>: <reason>", where <where> names the file, element or option.
#include <stdexcept>
#include <string>

namespace unfurl {

/// Bad data handed to a function: out-of-range index, non-finite coordinate, bad parameter value.
struct InvalidInput : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

/// A file that cannot be opened, read, parsed or written.
struct IoError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// A numerical method that cannot produce a result (singular system, no convergence where required).
struct SolverError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// An OpenGL failure: no context, shader compile or link error (with the GLSL log), bad framebuffer.
struct GlError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// A long computation stopped because its caller raised Progress::cancel (core/flatten/progress.h).
struct Cancelled : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Joins a location and a reason into the one-line message format used by every error.
std::string error_message(const std::string& where, const std::string& reason);

}  // namespace unfurl
