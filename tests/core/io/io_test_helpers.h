#pragma once
/// Helpers for the IO tests: scratch files, exception capture, mesh comparison.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "core/error.h"
#include "core/mesh/tri_mesh.h"
#include "support/test_paths.h"

namespace unfurl::test {

/// Writes bytes to <scratch_dir(dir)>/<name> and returns the full path.
inline std::string write_scratch(const std::string& dir, const std::string& name, const std::string& bytes) {
  const std::string path = scratch_dir(dir) + "/" + name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << bytes;
  return path;
}

/// Runs f, expecting it to throw exactly E; returns what() ("" and a test failure otherwise).
template <class E, class F>
std::string thrown_message(F&& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "threw the wrong exception type: " << e.what();
    return {};
  }
  ADD_FAILURE() << "did not throw";
  return {};
}

/// The message names the file, states the reason, and is one line.
#define EXPECT_ONE_LINE_ERROR(message, file, reason)     \
  do {                                                   \
    const std::string& m_ = (message);                   \
    EXPECT_NE(m_.find(file), std::string::npos) << m_;   \
    EXPECT_NE(m_.find(reason), std::string::npos) << m_; \
    EXPECT_EQ(m_.find('\n'), std::string::npos) << m_;   \
  } while (0)

/// Exact equality of the index matrices and coordinates within tol.
inline void expect_same_mesh(const TriMesh& a, const TriMesh& b, double tol) {
  ASSERT_EQ(a.V.rows(), b.V.rows());
  ASSERT_EQ(a.F.rows(), b.F.rows());
  ASSERT_EQ(a.UV.rows(), b.UV.rows());
  ASSERT_EQ(a.FUV.rows(), b.FUV.rows());
  EXPECT_TRUE(a.F == b.F);
  EXPECT_TRUE(a.FUV == b.FUV);
  if (a.V.size() > 0) {
    EXPECT_LE((a.V - b.V).cwiseAbs().maxCoeff(), tol);
  }
  if (a.UV.size() > 0) {
    EXPECT_LE((a.UV - b.UV).cwiseAbs().maxCoeff(), tol);
  }
}

}  // namespace unfurl::test
