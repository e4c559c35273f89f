#pragma once
// Seeded mutation of valid input files, for the readers' mutation tests: every mutated file must either load
// into a valid object or make the reader throw hnav::InputError — never another exception, a crash, a hang or a
// huge allocation. Include this header in exactly one source file of a test binary: it replaces the global
// operator new so that, while a mutation runs, an allocation over kAllocationLimit fails the test.

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <functional>
#include <new>
#include <random>
#include <string>
#include <vector>

#include "hnav/core/error.hpp"

namespace hnav::testing {

/// Largest single allocation a reader may make for a mutated input of a few kilobytes.
inline constexpr std::size_t kAllocationLimit = std::size_t{256} << 20;

/// Set while a mutated input is being read; the replaced operator new then refuses huge allocations.
inline std::atomic<bool> g_guard_allocations{false};
/// Size of the last refused allocation (0: none).
inline std::atomic<std::size_t> g_refused_allocation{0};

/// One mutation of `text`: a description (for failure messages) and the result.
struct Mutant {
  std::string what;
  std::string bytes;
};

/// Values substituted for numbers: out of every range, not numbers at all, or beyond int and float.
inline const std::vector<std::string>& extremeNumbers() {
  static const std::vector<std::string> values = {"1e308",  "-1e308", "nan",     "inf",        "-inf",
                                                  "99999999999", "-99999999999", "0", "-0", "1e-308",
                                                  "4294967296", "-1", "2147483648", "1e39", "0x7fffffff"};
  return values;
}

/// Mutates `original` with a seeded generator: bit flips, truncation, a duplicated or deleted span, random bytes,
/// or one number replaced by an extreme value.
/// (start, length) of every decimal number in s, left to right, not overlapping: an optional sign directly before
/// digits, digits, an optional fraction ('.' and digits) and an optional exponent (e or E, a sign, digits).
inline std::vector<std::pair<std::size_t, std::size_t>> numberSpans(const std::string& s) {
  const auto digit = [&](std::size_t k) { return k < s.size() && s[k] >= '0' && s[k] <= '9'; };
  std::vector<std::pair<std::size_t, std::size_t>> spans;
  std::size_t i = 0;
  while (i < s.size()) {
    const bool signed_number = (s[i] == '-' || s[i] == '+') && digit(i + 1);
    if (!signed_number && !digit(i)) {
      ++i;
      continue;
    }
    const std::size_t start = i;
    if (signed_number) ++i;
    while (digit(i)) ++i;
    if (i < s.size() && s[i] == '.') {
      ++i;
      while (digit(i)) ++i;
    }
    if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
      std::size_t k = i + 1;
      if (k < s.size() && (s[k] == '-' || s[k] == '+')) ++k;
      if (digit(k)) {
        i = k;
        while (digit(i)) ++i;
      }
    }
    spans.emplace_back(start, i - start);
  }
  return spans;
}

inline Mutant mutate(const std::string& original, std::mt19937_64& rng) {
  Mutant m{"", original};
  std::string& s = m.bytes;
  auto pick = [&rng](std::size_t n) { return n == 0 ? std::size_t{0} : static_cast<std::size_t>(rng() % n); };
  switch (rng() % 6) {
    case 0: {  // 1–4 bit flips
      const int flips = 1 + static_cast<int>(rng() % 4);
      for (int k = 0; k < flips && !s.empty(); ++k) {
        const std::size_t at = pick(s.size());
        s[at] = static_cast<char>(s[at] ^ (1 << (rng() % 8)));
        m.what += "flip@" + std::to_string(at) + " ";
      }
      break;
    }
    case 1: {  // truncation
      const std::size_t keep = pick(s.size());
      s.resize(keep);
      m.what = "truncate to " + std::to_string(keep);
      break;
    }
    case 2: {  // a span duplicated in place
      const std::size_t begin = pick(s.size()), length = 1 + pick(std::min<std::size_t>(s.size() - begin, 200));
      s.insert(begin, s.substr(begin, length));
      m.what = "duplicate [" + std::to_string(begin) + ", +" + std::to_string(length) + ")";
      break;
    }
    case 3: {  // a span deleted
      const std::size_t begin = pick(s.size()), length = 1 + pick(std::min<std::size_t>(s.size() - begin, 200));
      s.erase(begin, length);
      m.what = "delete [" + std::to_string(begin) + ", +" + std::to_string(length) + ")";
      break;
    }
    case 4: {  // random bytes inserted
      const std::size_t at = pick(s.size() + 1), count = 1 + pick(8);
      std::string noise;
      for (std::size_t k = 0; k < count; ++k) noise.push_back(static_cast<char>(rng() % 256));
      s.insert(at, noise);
      m.what = "insert " + std::to_string(count) + " bytes @" + std::to_string(at);
      break;
    }
    default: {  // one number replaced by an extreme value
      const std::vector<std::pair<std::size_t, std::size_t>> spans = numberSpans(s);
      const std::string& value = extremeNumbers()[pick(extremeNumbers().size())];
      if (spans.empty()) {
        s += value;
        m.what = "append " + value;
      } else {
        const auto [at, length] = spans[pick(spans.size())];
        m.what = "number '" + s.substr(at, length) + "' @" + std::to_string(at) + " -> " + value;
        s.replace(at, length, value);
      }
    }
  }
  return m;
}

/// Runs `load(bytes)` on `count` seeded mutants of `original`. `load` reads the bytes (typically by writing them
/// to a file and calling the reader) and checks that what it loaded is valid, returning an empty string or a
/// reason it is not. Fails the test for any exception other than InputError, a huge allocation, an invalid
/// object, or a mutant that takes longer than `max_seconds`. Returns how many mutants were rejected.
inline int expectInputErrorOrValid(const std::string& original, int count, std::uint64_t seed,
                                   const std::function<std::string(const std::string&)>& load,
                                   double max_seconds = 2.0) {
  std::mt19937_64 rng(seed);
  int rejected = 0;
  for (int i = 0; i < count; ++i) {
    const Mutant m = mutate(original, rng);
    SCOPED_TRACE("mutant " + std::to_string(i) + ": " + m.what);
    const auto start = std::chrono::steady_clock::now();
    g_refused_allocation = 0;
    g_guard_allocations = true;
    try {
      const std::string invalid = load(m.bytes);
      g_guard_allocations = false;
      EXPECT_EQ(invalid, "") << "loaded an invalid object";
    } catch (const hnav::InputError& e) {
      g_guard_allocations = false;
      ++rejected;
      const std::string what = e.what();
      EXPECT_EQ(what.find('\n'), std::string::npos) << "message is not one line: " << what;
    } catch (const std::bad_alloc&) {
      g_guard_allocations = false;
      ADD_FAILURE() << "allocation of " << g_refused_allocation.load() << " bytes (bad_alloc)";
    } catch (const std::exception& e) {
      g_guard_allocations = false;
      ADD_FAILURE() << "threw a non-InputError exception: " << e.what();
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_LT(seconds, max_seconds) << "took " << seconds << " s";
  }
  return rejected;
}

}  // namespace hnav::testing

// Replaced global allocation (see the file comment): malloc/free underneath, refusing huge requests while guarded.
// GCC pairs the inlined bodies of these replacements and warns that free() meets operator new; here it is meant.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t size) {
  if (hnav::testing::g_guard_allocations && size > hnav::testing::kAllocationLimit) {
    hnav::testing::g_refused_allocation = size;
    throw std::bad_alloc();
  }
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return ::operator new(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return ::operator new(size);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept { return ::operator new(size, std::nothrow); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
#pragma GCC diagnostic pop
