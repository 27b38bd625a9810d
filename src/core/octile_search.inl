// Internal to geodesic.cpp: the Octile bucket loop. geodesic.cpp includes this file once per
// search kernel (portable, AVX-512, AVX2), each time inside a namespace that first defines `Relax`
// (one settled cell's eight relaxations), the vector ones inside their target regions. Hence no
// include guard: every inclusion is a separate copy of the loop, compiled for its own instruction
// set, with no symbol shared between the copies.

// Settles cells bucket by bucket, writing them to `order` as padded indices (and, with
// kWriteAsSettled, their field values through `out`).
template <bool kWriteAsSettled, bool kPrefetch>
SearchResult search(std::uint64_t* keys, Queue& q, const Padding& pad, int* order,
                    const FieldWriter& out, StopRule& stop) {
  const std::ptrdiff_t W = pad.W;
  const Relax relax(keys, W);
  std::size_t settled = 0;
  for (std::int64_t cur = 0; q.tail(cur) + q.tail(cur + 1) + q.tail(cur + 2) > 0; ++cur) {
    assert(cur < kMaxBucket && "geodesic distance too long for float grid units");
    // Every cell at distance <= limit lies in a bucket below cur.
    if (static_cast<double>(cur) > stop.limit) return {settled, cur};
    const std::size_t bucket_first = settled;
    const BucketLimits limits = BucketLimits::of(cur);
    const std::size_t count = q.tail(cur);
    // Worst case per settled cell: 4 orthogonal writes to cur + 1, 4 diagonal writes to either;
    // kQueueSlack more because a kernel may write whole vectors at a tail.
    q.reserve(cur + 1, 8 * count + kQueueSlack);
    q.reserve(cur + 2, 4 * count + kQueueSlack);
    // Relaxations from this bucket go to the next two slots only, so this one is stable.
    const std::int32_t* bucket = q.data(cur);
    Tails tails{q.data(cur + 1), q.data(cur + 2), q.tail(cur + 1), q.tail(cur + 2)};
    for (std::size_t i = 0; i < count; ++i) {
      const std::ptrdiff_t u = bucket[i];
      if constexpr (kPrefetch) {
        // The 3 x 3 keys around the cell settled kPrefetchAhead cells later: on grids beyond the
        // cache their loads would otherwise stall the relaxation chain. A cache line holds 8
        // keys, so the left and right columns' lines cover the middle one; prefetching the
        // middle column only misses the lines a wavefront enters sideways. Near the end of the
        // bucket that cell lies in the next one, as far as it is queued yet: in a maze most
        // buckets hold fewer cells than the prefetch distance.
        const std::size_t later = i + kPrefetchAhead;
        std::ptrdiff_t ahead = bucket[count - 1];
        if (later < count) {
          ahead = bucket[later];
        } else if (later - count < tails.t1) {
          ahead = tails.q1[later - count];
        }
        __builtin_prefetch(keys + ahead - W - 1, 1);
        __builtin_prefetch(keys + ahead - W + 1, 1);
        __builtin_prefetch(keys + ahead - 1, 1);
        __builtin_prefetch(keys + ahead + 1, 1);
        __builtin_prefetch(keys + ahead + W - 1, 1);
        __builtin_prefetch(keys + ahead + W + 1, 1);
      }
      const std::uint64_t ku = keys[u];
      if (distanceBits(ku) < limits.cur_bits) continue;  // stale: settled in an earlier bucket
      if constexpr (kWriteAsSettled) out.write(settled, pad.unpad(u), ku);
      order[settled++] = static_cast<int>(u);
      relax.cell(u, ku, limits, tails);
    }
    q.tail(cur + 1) = tails.t1;
    q.tail(cur + 2) = tails.t2;
    q.tail(cur) = 0;
    if (stop.flags != nullptr && stop.missing > 0) stop.scan(keys, order, bucket_first, settled);
  }
  return {settled, -1};
}
