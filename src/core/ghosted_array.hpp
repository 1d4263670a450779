#pragma once
// Structure-of-arrays storage for a structured block with ghost layers: `ncomp` components, each a
// contiguous (ni + 2g) x (nj + 2g) x (nk + 2g) array, i fastest. Interior indices run 0..n-1, ghosts
// -g..-1 and n..n+g-1. A view is non-owning (pointer + strides) so kernels take it by value; indices are
// checked in debug builds only.

#include <cassert>
#include <cstdint>
#include <vector>

#include "core/index_box.hpp"
#include "core/large_pages.hpp"

namespace freeflight {

struct ArrayLayout {
  std::array<int, 3> n{0, 0, 0};  // interior size
  int ghosts = 0;
  int ncomp = 1;

  constexpr std::int64_t stride_j() const { return n[0] + 2 * ghosts; }
  constexpr std::int64_t stride_k() const { return stride_j() * (n[1] + 2 * ghosts); }
  constexpr std::int64_t stride_comp() const { return stride_k() * (n[2] + 2 * ghosts); }
  constexpr std::int64_t total() const { return stride_comp() * ncomp; }
  constexpr std::int64_t offset(int i, int j, int k) const {
    return (i + ghosts) + (j + ghosts) * stride_j() + (k + ghosts) * stride_k();
  }
  constexpr IndexBox interior() const { return {{0, 0, 0}, {n[0], n[1], n[2]}}; }
  constexpr IndexBox with_ghosts() const { return interior().grown(ghosts); }
};

template <class T>
struct ArrayView {
  T* data = nullptr;
  ArrayLayout layout;

  constexpr T& operator()(int i, int j, int k, int c = 0) const {
    assert(c >= 0 && c < layout.ncomp);
    assert(layout.with_ghosts().contains(i, j, k));
    return data[layout.offset(i, j, k) + c * layout.stride_comp()];
  }
  // Pointer to the start of component c, for kernels that walk with strides themselves.
  constexpr T* component(int c) const { return data + c * layout.stride_comp(); }
};

template <class T>
class GhostedArray {
 public:
  GhostedArray() = default;
  GhostedArray(std::array<int, 3> n, int ghosts, int ncomp, T fill = T{})
      : m_layout{n, ghosts, ncomp}, m_data(static_cast<std::size_t>(m_layout.total()), fill) {}

  const ArrayLayout& layout() const { return m_layout; }
  ArrayView<T> view() { return {m_data.data(), m_layout}; }
  ArrayView<const T> view() const { return {m_data.data(), m_layout}; }
  T& operator()(int i, int j, int k, int c = 0) { return view()(i, j, k, c); }
  const T& operator()(int i, int j, int k, int c = 0) const { return view()(i, j, k, c); }
  LargeVector<T>& storage() { return m_data; }
  const LargeVector<T>& storage() const { return m_data; }

 private:
  ArrayLayout m_layout;
  LargeVector<T> m_data;  // huge pages where the kernel gives them (core/large_pages.hpp)
};

}  // namespace freeflight
