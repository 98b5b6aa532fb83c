#pragma once
/// @file
/// A small, fully specified pseudo-random generator. std::mt19937 is
/// portable but the standard distributions are not, so everything seeded in
/// rhocop (generated maps, robot placement, random dropping) draws from this
/// generator and its own distributions: the same seed gives the same numbers
/// on every platform and standard library.

#include <array>
#include <cstdint>
#include <limits>
#include <span>
#include <utility>

namespace rhocop {

/// xoshiro256** (Blackman and Vigna), seeded through splitmix64.
class Rng {
 public:
  explicit constexpr Rng(std::uint64_t seed) noexcept {
    for (auto& word : state_) {
      seed += 0x9E3779B97F4A7C15ULL;
      std::uint64_t z = seed;
      z = (z ^ (z >> 30U)) * 0xBF58476D1CE4E5B9ULL;
      z = (z ^ (z >> 27U)) * 0x94D049BB133111EBULL;
      word = z ^ (z >> 31U);
    }
  }

  /// The generator's whole state, for saving; from_state() resumes it.
  [[nodiscard]] constexpr std::array<std::uint64_t, 4> state() const noexcept {
    return {state_[0], state_[1], state_[2], state_[3]};
  }
  /// The generator that state() described: it draws what that one would
  /// have drawn next.
  [[nodiscard]] static constexpr Rng from_state(
      const std::array<std::uint64_t, 4>& words) noexcept {
    Rng rng(0);
    for (std::size_t i = 0; i < 4; ++i) {
      rng.state_[i] = words[i];
    }
    return rng;
  }

  /// The next 64 uniformly distributed bits.
  constexpr std::uint64_t next() noexcept {
    const std::uint64_t result = rotl(state_[1] * 5U, 7) * 9U;
    const std::uint64_t t = state_[1] << 17U;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = rotl(state_[3], 45);
    return result;
  }

  /// Uniform in [0, bound), without modulo bias; bound must be positive.
  constexpr std::uint64_t below(std::uint64_t bound) noexcept {
    const std::uint64_t threshold = (std::numeric_limits<std::uint64_t>::max() - bound + 1) % bound;
    for (;;) {
      const std::uint64_t r = next();
      if (r >= threshold) {
        return r % bound;
      }
    }
  }

  /// Uniform in [0, 1) with 53 random bits.
  constexpr double uniform() noexcept { return static_cast<double>(next() >> 11U) * 0x1.0p-53; }

  /// True with probability p.
  constexpr bool bernoulli(double p) noexcept { return uniform() < p; }

  /// Fisher-Yates shuffle.
  template <typename T>
  constexpr void shuffle(std::span<T> items) noexcept {
    for (std::size_t i = items.size(); i > 1; --i) {
      const auto j = static_cast<std::size_t>(below(i));
      std::swap(items[i - 1], items[j]);
    }
  }

 private:
  static constexpr std::uint64_t rotl(std::uint64_t x, int k) noexcept {
    return (x << static_cast<unsigned>(k)) | (x >> static_cast<unsigned>(64 - k));
  }

  std::uint64_t state_[4]{};
};

}  // namespace rhocop
