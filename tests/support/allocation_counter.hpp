#ifndef LUMBRICUS_TESTS_SUPPORT_ALLOCATION_COUNTER_HPP
#define LUMBRICUS_TESTS_SUPPORT_ALLOCATION_COUNTER_HPP
// Counts heap allocations program-wide by replacing every replaceable form of the global
// operator new / delete, so that a test can show a hot path does not allocate:
//
//   const std::size_t before = lumbricus::test::allocations();
//   ...                                       // the code under test
//   CHECK(lumbricus::test::allocations() == before);
//
// INCLUDE THIS HEADER IN EXACTLY ONE TRANSLATION UNIT PER EXECUTABLE. The replacement operators
// below are ordinary (non-inline) definitions, as the standard requires of replacements
// ([replacement.functions]), so a second TU including it gives duplicate-symbol link errors.
// Each tests/unit/test_*.cpp is its own executable (linked with test_main.cpp, which does not
// include it), so every test source that needs the counter may include it once.
//
// Every form forwards to malloc / aligned_alloc / free, so new and delete always match, and
// AddressSanitizer (LUMBRICUS_SANITIZE=ON builds) intercepts those calls: the counting and the
// leak / use-after-free checks both stay valid under ASan.

#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>

namespace lumbricus::test {

namespace detail {
// Constant-initialized, so it is usable by allocations made during dynamic initialization.
inline std::atomic<std::size_t> allocation_count{0};

inline void* counted(std::size_t n) {
  allocation_count.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(n == 0 ? 1 : n);
}
inline void* counted(std::size_t n, std::align_val_t alignment) {
  allocation_count.fetch_add(1, std::memory_order_relaxed);
  const auto a = static_cast<std::size_t>(alignment);
  return std::aligned_alloc(a, ((n == 0 ? 1 : n) + a - 1) / a * a);  // needs a multiple of a
}
inline void* or_throw(void* p) {
  if (p == nullptr) throw std::bad_alloc();
  return p;
}
}  // namespace detail

/// Number of global operator new calls (every form) since the program started.
inline std::size_t allocations() {
  return detail::allocation_count.load(std::memory_order_relaxed);
}

}  // namespace lumbricus::test

// ---- The replacement allocation functions (non-inline: once per program). ---------------------
// GCC sees the replaced operator new (malloc) and delete (free) inlined into one function and
// reports -Wmismatched-new-delete; the pair is matched by construction here.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t n) {
  return lumbricus::test::detail::or_throw(lumbricus::test::detail::counted(n));
}
void* operator new[](std::size_t n) {
  return lumbricus::test::detail::or_throw(lumbricus::test::detail::counted(n));
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  return lumbricus::test::detail::counted(n);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  return lumbricus::test::detail::counted(n);
}
void* operator new(std::size_t n, std::align_val_t a) {
  return lumbricus::test::detail::or_throw(lumbricus::test::detail::counted(n, a));
}
void* operator new[](std::size_t n, std::align_val_t a) {
  return lumbricus::test::detail::or_throw(lumbricus::test::detail::counted(n, a));
}
void* operator new(std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  return lumbricus::test::detail::counted(n, a);
}
void* operator new[](std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  return lumbricus::test::detail::counted(n, a);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete(void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept {
  std::free(p);
}
#pragma GCC diagnostic pop

#endif  // LUMBRICUS_TESTS_SUPPORT_ALLOCATION_COUNTER_HPP
