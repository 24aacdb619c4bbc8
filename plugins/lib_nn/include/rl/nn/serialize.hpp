// rl/nn/serialize.hpp — Eigen matrices through rl::sdk::ByteWriter/ByteReader.
#pragma once

#include <rl/nn/types.hpp>
#include <rl/sdk/error.hpp>
#include <rl/sdk/serialize.hpp>
#include <string>

namespace rl::nn {

// Writes rows, cols, then the coefficients (column-major).
template <class Derived>
void save_matrix(sdk::ByteWriter& out, const Eigen::PlainObjectBase<Derived>& m) {
  out.pod<int64_t>(m.rows());
  out.pod<int64_t>(m.cols());
  out.bytes(m.data(), static_cast<uint64_t>(m.size()) * sizeof(typename Derived::Scalar));
}

// Reads what save_matrix wrote into m, which must already have the saved
// shape (a checkpoint loads into an instance created with the same parameters).
template <class Derived>
void load_matrix(sdk::ByteReader& in, Eigen::PlainObjectBase<Derived>& m, const char* what) {
  const auto rows = in.pod<int64_t>();
  const auto cols = in.pod<int64_t>();
  if (rows != m.rows() || cols != m.cols())
    throw sdk::invalid_argument(std::string("checkpoint: ") + what + " was saved as " +
                                std::to_string(rows) + "×" + std::to_string(cols) +
                                " where this instance has " + std::to_string(m.rows()) + "×" +
                                std::to_string(m.cols()) + " (different parameters?)");
  in.bytes(m.data(), static_cast<uint64_t>(m.size()) * sizeof(typename Derived::Scalar));
}

// Reads a matrix of any shape, resizing m (for buffers whose fill varies).
template <class Derived>
void load_matrix_resize(sdk::ByteReader& in, Eigen::PlainObjectBase<Derived>& m) {
  const auto rows = in.pod<int64_t>();
  const auto cols = in.pod<int64_t>();
  if (rows < 0 || cols < 0 || rows * cols > (int64_t{1} << 36))
    throw sdk::Error(RL_STATUS_IO, "checkpoint: corrupt matrix shape");
  m.resize(rows, cols);
  in.bytes(m.data(), static_cast<uint64_t>(m.size()) * sizeof(typename Derived::Scalar));
}

}  // namespace rl::nn
