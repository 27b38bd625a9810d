// The portable Octile search kernel: scalar C++, for any CPU, compiled without instruction-set
// flags like geodesic.cpp, so it may use the standard library (octile_kernel.hpp).
#include <algorithm>
#include <cstddef>
#include <cstdint>

#include "octile_kernel.hpp"
#include "octile_search.inl"

namespace dc::detail::octile {
namespace {

// A real push needs the old distance to lie in a later bucket than the offer's: cur + 1 for
// orthogonal offers, cur + 1 or cur + 2 for diagonal ones. Pushes are branchless: the cell is
// always written at the tail, and the tail advances only when the push is real.
struct Relax {
  std::uint64_t* keys;
  std::ptrdiff_t W;

  Relax(std::uint64_t* k, std::ptrdiff_t padded_width) : keys(k), W(padded_width) {}
  [[gnu::always_inline]] void cell(std::ptrdiff_t u, std::uint64_t ku, const BucketLimits& b,
                                   Tails& t) const {
    const Offers o = offersOf(ku, b);
    const std::uint64_t kE = keys[u + 1];
    const std::uint64_t kW = keys[u - 1];
    const std::uint64_t kN = keys[u + W];
    const std::uint64_t kS = keys[u - W];
    const std::uint64_t ko = keyOf(o.ortho, o.owner);
    std::int32_t* const q1 = t.q1;
    std::size_t t1 = t.t1;
    auto ortho = [&](std::ptrdiff_t v, std::uint64_t kv, std::uint64_t code) {
      keys[v] = std::min(ko | code, kv);
      q1[t1] = static_cast<std::int32_t>(v);
      t1 += kv >= b.b2_key;  // blocked (key 0) never qualifies
    };
    ortho(u + 1, kE, 2);
    ortho(u - 1, kW, 3);
    ortho(u + W, kN, 4);
    ortho(u - W, kS, 5);

    const bool near = o.near;
    std::int32_t* const qd = near ? q1 : t.q2;
    std::size_t td = near ? t1 : t.t2;
    // A push needs kv > limit; a diagonal whose corner is blocked offers all ones and may not
    // push, so its limit is all ones too.
    const std::uint64_t limit = (near ? b.b2_key : b.b3_key) - 1;
    const std::uint64_t kd = keyOf(o.diag, o.owner);
    const std::uint64_t cE = std::uint64_t{kE == kBlocked};
    const std::uint64_t cW = std::uint64_t{kW == kBlocked};
    const std::uint64_t cN = std::uint64_t{kN == kBlocked};
    const std::uint64_t cS = std::uint64_t{kS == kBlocked};
    auto diag = [&](std::ptrdiff_t v, std::uint64_t closed, std::uint64_t code) {
      const std::uint64_t kv = keys[v];
      keys[v] = std::min((kd | code) | (std::uint64_t{0} - closed), kv);
      qd[td] = static_cast<std::int32_t>(v);
      td += kv > (limit | (std::uint64_t{0} - closed));
    };
    diag(u + W + 1, cE | cN, 6);
    diag(u + W - 1, cW | cN, 7);
    diag(u - W + 1, cE | cS, 8);
    diag(u - W - 1, cW | cS, 9);
    if (near) {
      t.t1 = td;
    } else {
      t.t1 = t1;
      t.t2 = td;
    }
  }
};

}  // namespace

namespace portable {

SearchResult search(SearchMode mode, std::uint64_t* keys, Queue& q, const Padding& pad, int* order,
                    const FieldWriter& out, StopRule& stop) {
  return searchIn<Relax>(mode, keys, q, pad, order, out, stop);
}

}  // namespace portable
}  // namespace dc::detail::octile
