// render: the SIMD kernels of the octree walk and of the leaves. geometry.cpp includes this file
// twice, each time in a namespace of its own: once for baseline x86-64 (SSE2), once inside a
// region compiled for AVX2 with BMI (x86-64-v3 without FMA), which runs where the processor has
// it. The source is the same, four lanes at a time; the wider instruction set only encodes it
// in fewer instructions. Every lane performs exactly the operations of the portable scalar test
// and no FMA contracts them, so all kernels give the same hits bit for bit.

// kAvx2 (set by geometry.cpp before including this file): the build for AVX2, which has
// POPCNT and a one-instruction blend. They change how an operation is encoded, never an
// operation a lane performs.

// The set bits of an 8-bit mask: one POPCNT, or a table in the baseline build (x86-64 without
// POPCNT). It is on the chain of loads from a cell to its child.
inline uint32_t bitCount(uint32_t mask) {
    if constexpr (kAvx2)
        return static_cast<uint32_t>(__builtin_popcount(mask));
    else
        return octree::kBitCount[mask];
}

// Where child `child` of a cell with existence mask `mask` sits among its siblings
// (octree::childSlot).
inline uint32_t childSlot(uint32_t mask, uint32_t child) {
    return bitCount(mask & ((1u << child) - 1u));
}

// a where the mask's lane is set, b elsewhere (masks are all ones or all zeros per lane).
inline __m128 blend(__m128 mask, __m128 a, __m128 b) {
    if constexpr (kAvx2)
        return _mm_blendv_ps(b, a, mask);
    else
        return _mm_or_ps(_mm_and_ps(mask, a), _mm_andnot_ps(mask, b));
}

template <int Axis> inline __m128 pick(__m128 x, __m128 y, __m128 z) {
    return Axis == 0 ? x : Axis == 1 ? y : z;
}

// One vertex as a vector (x, y, z, 0): eight bytes and four, so nothing past the vertex is read.
inline __m128 loadVertex(const GroupQuery& q, uint32_t v) {
    const float* p = q.vertex(v);
    __m128 xy = _mm_loadl_pi(_mm_setzero_ps(), reinterpret_cast<const __m64*>(p));
    return _mm_movelh_ps(xy, _mm_load_ss(p + 2));
}

// The three vertices of four triangles, transposed to one vector per coordinate, each minus
// the ray origin; Kz is the ray's dominant axis, kx and ky follow it.
template <int Kz>
inline void gather4(const GroupQuery& q, const uint32_t* refs, const RayData& r, __m128 out[3][3]) {
    constexpr int Kx = (Kz + 1) % 3, Ky = (Kx + 1) % 3;
    const fb::Triangle* t[4];
    for (int i = 0; i < 4; ++i) t[i] = &q.view.triangles[refs[i] - q.sphereCount];
    for (int v = 0; v < 3; ++v) {
        auto index = [&](int i) { return v == 0 ? t[i]->v0() : v == 1 ? t[i]->v1() : t[i]->v2(); };
        __m128 x = loadVertex(q, index(0)), y = loadVertex(q, index(1)),
               z = loadVertex(q, index(2)), w = loadVertex(q, index(3));
        _MM_TRANSPOSE4_PS(x, y, z, w);
        out[v][0] = _mm_sub_ps(pick<Kx>(x, y, z), _mm_set1_ps(r.origin[Kx]));
        out[v][1] = _mm_sub_ps(pick<Ky>(x, y, z), _mm_set1_ps(r.origin[Ky]));
        out[v][2] = _mm_sub_ps(pick<Kz>(x, y, z), _mm_set1_ps(r.origin[Kz]));
    }
}

// Four triangles at once, with exactly the scalar test's operations per lane, so each lane's
// result is bit-identical to hitTriangle's; lanes that need the double-precision edge rule
// go through hitTriangle itself. Only the lanes set in `lanes` count; every one of the four
// references must name a triangle (an unused lane repeats a used one).
template <bool AnyHit>
bool triangles4(const GroupQuery& q, const uint32_t* refs, uint32_t lanes, const RayData& r,
                float tMin, Nearest& best) {
    __m128 p[3][3];
    switch (r.kz) {
    case 0:
        gather4<0>(q, refs, r, p);
        break;
    case 1:
        gather4<1>(q, refs, r, p);
        break;
    default:
        gather4<2>(q, refs, r, p);
        break;
    }
    const __m128 sx = _mm_set1_ps(r.sx), sy = _mm_set1_ps(r.sy), sz = _mm_set1_ps(r.sz);
    __m128 akx = p[0][0], aky = p[0][1], akz = p[0][2];
    __m128 bkx = p[1][0], bky = p[1][1], bkz = p[1][2];
    __m128 ckx = p[2][0], cky = p[2][1], ckz = p[2][2];
    __m128 ax = _mm_sub_ps(akx, _mm_mul_ps(sx, akz)), ay = _mm_sub_ps(aky, _mm_mul_ps(sy, akz));
    __m128 bx = _mm_sub_ps(bkx, _mm_mul_ps(sx, bkz)), by = _mm_sub_ps(bky, _mm_mul_ps(sy, bkz));
    __m128 cx = _mm_sub_ps(ckx, _mm_mul_ps(sx, ckz)), cy = _mm_sub_ps(cky, _mm_mul_ps(sy, ckz));
    __m128 u = _mm_sub_ps(_mm_mul_ps(cx, by), _mm_mul_ps(cy, bx));
    __m128 v = _mm_sub_ps(_mm_mul_ps(ax, cy), _mm_mul_ps(ay, cx));
    __m128 w = _mm_sub_ps(_mm_mul_ps(bx, ay), _mm_mul_ps(by, ax));
    const __m128 zero = _mm_setzero_ps();
    int onEdge = _mm_movemask_ps(
        _mm_or_ps(_mm_cmpeq_ps(u, zero), _mm_or_ps(_mm_cmpeq_ps(v, zero), _mm_cmpeq_ps(w, zero))));
    __m128 anyNegative =
        _mm_or_ps(_mm_cmplt_ps(u, zero), _mm_or_ps(_mm_cmplt_ps(v, zero), _mm_cmplt_ps(w, zero)));
    __m128 anyPositive =
        _mm_or_ps(_mm_cmpgt_ps(u, zero), _mm_or_ps(_mm_cmpgt_ps(v, zero), _mm_cmpgt_ps(w, zero)));
    __m128 det = _mm_add_ps(_mm_add_ps(u, v), w);
    __m128 tScaled = _mm_add_ps(
        _mm_add_ps(_mm_mul_ps(u, _mm_mul_ps(sz, akz)), _mm_mul_ps(v, _mm_mul_ps(sz, bkz))),
        _mm_mul_ps(w, _mm_mul_ps(sz, ckz)));
    __m128 inv = _mm_div_ps(_mm_set1_ps(1.0f), det);
    __m128 t = _mm_mul_ps(tScaled, inv);
    // t > tMin and finite (|t| < ∞ also rejects NaN).
    const __m128 absMask = _mm_castsi128_ps(_mm_set1_epi32(0x7FFFFFFF));
    __m128 ok = _mm_andnot_ps(_mm_and_ps(anyNegative, anyPositive), _mm_cmpneq_ps(det, zero));
    ok = _mm_and_ps(ok, _mm_cmpgt_ps(t, _mm_set1_ps(tMin)));
    ok = _mm_and_ps(ok, _mm_cmplt_ps(_mm_and_ps(t, absMask), _mm_set1_ps(INFINITY)));
    int hits = _mm_movemask_ps(ok) & ~onEdge & static_cast<int>(lanes);
    onEdge &= static_cast<int>(lanes);
    if (!(hits | onEdge)) return false;
    alignas(16) float ts[4], b1s[4], b2s[4];
    _mm_store_ps(ts, t);
    _mm_store_ps(b1s, _mm_mul_ps(v, inv));
    _mm_store_ps(b2s, _mm_mul_ps(w, inv));
    for (int i = 0; i < 4; ++i) {
        bool done = false;
        if (hits & (1 << i))
            done = offerTriangle<AnyHit>(q, refs[i], ts[i], b1s[i], b2s[i], best);
        else if (onEdge & (1 << i))
            done = testTriangle<AnyHit>(q, refs[i], r, tMin, best);
        if (AnyHit && done) return true;
    }
    return false;
}

// A leaf four references at a time, straight from the reference array. The builder sorts
// references, so spheres come first and the rest are triangles in runs of four; references
// that are excluded or name no primitive (a corrupt file) drop out of their run's lanes. A run
// of one goes through the four-lane test too: a branch to the scalar test for it costs more in
// mispredictions than the lanes it saves.
template <bool AnyHit, class Range>
bool leaf(const GroupQuery& q, Range range, const RayData& r, float tMin, Nearest& best) {
    uint32_t i = 0;
    for (; i < range.count && range[i] < q.sphereCount; ++i) {
        uint32_t ref = range[i];
        if (ref != q.excluded && testSphere<AnyHit>(q, ref, r, tMin, best) && AnyHit) return true;
    }
    for (; i < range.count; i += 4) {
        uint32_t batch[4], lanes = 0;
        for (uint32_t k = 0; k < 4; ++k) {
            uint32_t ref = i + k < range.count ? range[i + k] : q.primitives;
            batch[k] = ref;
            if (ref == q.excluded || ref >= q.primitives) continue;
            if (ref < q.sphereCount) { // out of order: only a corrupt file does this
                if (testSphere<AnyHit>(q, ref, r, tMin, best) && AnyHit) return true;
                continue;
            }
            lanes |= 1u << k;
        }
        if (!lanes) continue;
        uint32_t used = batch[__builtin_ctz(lanes)];
        for (uint32_t k = 0; k < 4; ++k)
            if (!(lanes & (1u << k))) batch[k] = used;
        bool done = triangles4<AnyHit>(q, batch, lanes, r, tMin, best);
        if (AnyHit && done) return true;
    }
    return false;
}

// A short leaf (octree::kShort): its list decoded to 32-bit references, eight values at a
// time, and then the leaf exactly as for a 32-bit list. The blocks of eight holding the list
// lie in the array (octree::shortBlocks).
template <bool AnyHit>
bool shortLeaf(const GroupQuery& q, const uint16_t* values, uint32_t count, uint32_t base,
               const RayData& r, float tMin, Nearest& best) {
    alignas(16) uint32_t list[octree::kShortMaxCount + 1];
    const __m128i zero = _mm_setzero_si128(), b = _mm_set1_epi32(static_cast<int>(base));
    for (uint32_t i = 0; i < count; i += 8) {
        __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(values + i));
        _mm_store_si128(reinterpret_cast<__m128i*>(list + i),
                        _mm_add_epi32(_mm_unpacklo_epi16(v, zero), b));
        _mm_store_si128(reinterpret_cast<__m128i*>(list + i + 4),
                        _mm_add_epi32(_mm_unpackhi_epi16(v, zero), b));
    }
    return leaf<AnyHit>(q, RefRange{list, 0, count}, r, tMin, best);
}

// The octree walk (Revelles et al. 2000, eight children at once): a cell carries the ray's
// plane crossings t0 (near faces) and t1 (far faces); the split planes are crossed at
// (t0 + t1) / 2, which gives all eight children's intervals in two vectors, with lanes in
// front-to-back order (lane k is child k ^ signMask). The child the ray enters first is walked
// next, the others met wait on the stack far to near.
template <bool AnyHit>
bool walk(const GroupQuery& q, const RayData& r, float tMin, Nearest& best,
          TraceCounters& counters) {
    const GroupView& gv = q.view;
    RootInterval root;
    if (!rootInterval(gv, r, tMin, best.t, root)) return false;
    Tally tally{counters};
    struct alignas(16) Entry {
        __m128 t0, t1;
        float entry;
        uint32_t cell;
        uint32_t level;
    };
    Entry stack[kStackSize];
    int top = 0;
    const __m128 half = _mm_set1_ps(0.5f);
    const __m128 widen = _mm_setr_ps(root.widen[0], root.widen[1], root.widen[2], 0.0f);
    const __m128 lower4 = _mm_set1_ps(root.lower);
    // Lane masks of the far half along each axis, per front-to-back child number k.
    static constexpr uint32_t kAll = 0xFFFFFFFFu;
    alignas(16) static constexpr uint32_t kFar[8][4] = {
        {0, 0, 0, 0},    {kAll, 0, 0, 0},    {0, kAll, 0, 0},    {kAll, kAll, 0, 0},
        {0, 0, kAll, 0}, {kAll, 0, kAll, 0}, {0, kAll, kAll, 0}, {kAll, kAll, kAll, 0}};
    const uint8_t* order = kFrontToBack[r.signMask].data();
    const fb::OctreeCell* cells = gv.cells.data();
    const uint32_t cellCount = static_cast<uint32_t>(gv.cells.size());
    const uint32_t* refs = gv.refs.data();
    const uint16_t* shortRefs = gv.shortRefs.data();

    Entry cur{_mm_setr_ps(root.t0[0], root.t0[1], root.t0[2], 0.0f),
              _mm_setr_ps(root.t1[0], root.t1[1], root.t1[2], 0.0f), root.entry, 0, 0};
    // Every cell walked starts no later than the limit: the root and a child met by the ray
    // before it, or one taken from the stack after the same test. Only leaves change it.
    float limit = cellLimit(best.t, root);
    while (true) {
        ++tally.visits;
        const fb::OctreeCell& cell = cells[cur.cell];
        uint32_t first = cell.first(), info = cell.info();
        if (!octree::isInner(info)) {
            // The list's bounds are checked here rather than when the file is opened (see
            // childrenInRange).
            if (leafInRange(gv, first, info)) {
                if (info & octree::kShort) {
                    uint32_t count = info & octree::kShortMaxCount;
                    tally.tests += count;
                    if (shortLeaf<AnyHit>(q, shortRefs + first, count, octree::shortBase(info), r,
                                          tMin, best) &&
                        AnyHit)
                        return true;
                } else {
                    tally.tests += info;
                    if (leaf<AnyHit>(q, RefRange{refs, first, info}, r, tMin, best) && AnyHit)
                        return true;
                }
                limit = cellLimit(best.t, root);
            }
        } else if (childrenInRange(cur.level, first, bitCount(info & 0xFFu), cellCount)) {
            // The children are read next; fetch their block while their intervals are worked
            // out.
            _mm_prefetch(reinterpret_cast<const char*>(cells + first), _MM_HINT_T0);
            __m128 t0 = cur.t0, t1 = cur.t1;
            __m128 tm = _mm_mul_ps(_mm_add_ps(t0, t1), half);
            __m128 nearIn = _mm_sub_ps(t0, widen), farIn = _mm_sub_ps(tm, widen);
            __m128 nearOut = _mm_add_ps(tm, widen), farOut = _mm_add_ps(t1, widen);
            // Lane k: the child's entry, the latest of its three near-face crossings (and
            // root.lower), and its exit, the earliest far-face crossing (and the limit).
            // Operands keep the portable walk's order, so NaNs resolve the same way.
            __m128 in = _mm_unpacklo_ps(nearIn, farIn), out = _mm_unpacklo_ps(nearOut, farOut);
            __m128 enter = _mm_max_ps(_mm_shuffle_ps(in, in, _MM_SHUFFLE(1, 0, 1, 0)), lower4);
            enter = _mm_max_ps(_mm_shuffle_ps(in, in, _MM_SHUFFLE(3, 3, 2, 2)), enter);
            __m128 leave =
                _mm_min_ps(_mm_shuffle_ps(out, out, _MM_SHUFFLE(1, 0, 1, 0)), _mm_set1_ps(limit));
            leave = _mm_min_ps(_mm_shuffle_ps(out, out, _MM_SHUFFLE(3, 3, 2, 2)), leave);
            __m128 enterNear =
                _mm_max_ps(_mm_shuffle_ps(nearIn, nearIn, _MM_SHUFFLE(2, 2, 2, 2)), enter);
            __m128 enterFar =
                _mm_max_ps(_mm_shuffle_ps(farIn, farIn, _MM_SHUFFLE(2, 2, 2, 2)), enter);
            __m128 leaveNear =
                _mm_min_ps(_mm_shuffle_ps(nearOut, nearOut, _MM_SHUFFLE(2, 2, 2, 2)), leave);
            __m128 leaveFar =
                _mm_min_ps(_mm_shuffle_ps(farOut, farOut, _MM_SHUFFLE(2, 2, 2, 2)), leave);
            uint32_t met =
                static_cast<uint32_t>(_mm_movemask_ps(_mm_cmple_ps(enterNear, leaveNear)) |
                                      (_mm_movemask_ps(_mm_cmple_ps(enterFar, leaveFar)) << 4));
            uint32_t mask = info & 0xFFu;
            met &= order[mask];
            // The child holding the point where the ray enters this cell: past the midplane
            // along every axis crossed at the mean before the entry. Its entry is this cell's
            // own, so when the ray meets it, it is walked next with that entry and this
            // comparison as its blend mask: the stored entry times and the lane table drop
            // out of the chain of dependent operations from one level to the next.
            __m128 entered = _mm_cmplt_ps(tm, _mm_set1_ps(cur.entry));
            uint32_t k0 = static_cast<uint32_t>(_mm_movemask_ps(entered)) & 7u;
            bool entersChild = (met >> k0) & 1u;
            if (met) {
                alignas(16) float enterT[8];
                _mm_store_ps(enterT, enterNear);
                _mm_store_ps(enterT + 4, enterFar);
                uint32_t nearest;
                __m128 nearestFar;
                float nearestEntry;
                if (entersChild) {
                    nearest = k0;
                    nearestFar = entered;
                    nearestEntry = cur.entry;
                } else {
                    nearest = static_cast<uint32_t>(__builtin_ctz(met));
                    nearestFar = _mm_load_ps(reinterpret_cast<const float*>(kFar[nearest]));
                    nearestEntry = enterT[nearest];
                }
                met &= ~(1u << nearest);
                while (met) {
                    int k = highestBit(met);
                    met &= ~(1u << k);
                    __m128 far = _mm_load_ps(reinterpret_cast<const float*>(kFar[k]));
                    uint32_t child = static_cast<uint32_t>(k) ^ r.signMask;
                    stack[top++] = {blend(far, tm, t0), blend(far, t1, tm), enterT[k],
                                    first + childSlot(mask, child), cur.level + 1};
                }
                uint32_t child = nearest ^ r.signMask;
                cur = {blend(nearestFar, tm, t0), blend(nearestFar, t1, tm), nearestEntry,
                       first + childSlot(mask, child), cur.level + 1};
                continue;
            }
        }
        // The nearest waiting cell that starts no later than the limit; those that start
        // beyond the nearest hit cannot hold a nearer one.
        while (true) {
            if (top == 0) return false;
            const Entry& e = stack[--top];
            if (!(e.entry > limit)) {
                cur = e;
                break;
            }
        }
    }
}
