#pragma once
/// The error of a command-line mistake (exit code 2), shared by `unfurl` and `unfurl-viewer`.
#include <stdexcept>

namespace unfurl::cli {

/// Something the user typed wrong: an unknown flag, a malformed or out-of-range value. The message is
/// one line naming the option and the reason.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace unfurl::cli
