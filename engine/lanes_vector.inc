// The vector helpers of the loops compiled once per instruction set (engine/laws/
// linear_lanes_kernel.inc, engine/particle_lanes_kernel.inc): included inside their unnamed
// namespace, after REPOSE_LANES_WIDTH (doubles per vector register: 2 for SSE2, 4 for AVX2, 8 for
// AVX-512) is defined.
//
// Written with GCC's vector types (one value per lane, the arithmetic lane by lane, comparisons
// giving masks of all ones or zeros, `mask ? a : b` a select), so that the lanes are exactly what
// is written: each lane makes the IEEE operations of the scalar code it mirrors, in its order.
// No #include: the units include nothing that defines inline functions (see
// engine/laws/linear_lanes.hpp why).

#if !defined(REPOSE_LANES_WIDTH)
#error "define REPOSE_LANES_WIDTH before including lanes_vector.inc"
#endif

constexpr int kWidth = REPOSE_LANES_WIDTH;
typedef double Lanes __attribute__((vector_size(kWidth * sizeof(double))));
typedef std::int64_t Mask __attribute__((vector_size(kWidth * sizeof(double))));

inline Lanes splat(double a) {
  Lanes r;
  for (int k = 0; k < kWidth; ++k) r[k] = a;
  return r;
}
// kWidth consecutive doubles (any alignment).
inline Lanes load(const double* p) {
  Lanes r;
  __builtin_memcpy(&r, p, sizeof r);
  return r;
}
inline void store(double* p, Lanes v) {
  __builtin_memcpy(p, &v, sizeof v);
}
// p[index[k]] in lane k (Index: std::size_t, or std::uint32_t read straight from a list).
template <class Index>
inline Lanes gather(const double* p, const Index* index) {
  Lanes r;
  for (int k = 0; k < kWidth; ++k) r[k] = p[index[k]];
  return r;
}
// The pairs p[2 index[k]], p[2 index[k] + 1] (a position's x and y, a history's two springs) as
// lanes of the first and of the second: one 16-byte load per lane, then shuffles.
typedef double Pair __attribute__((vector_size(2 * sizeof(double))));
inline Pair load_pair(const double* p) {
  Pair r;
  __builtin_memcpy(&r, p, sizeof r);
  return r;
}
template <class Index>
inline void gather_pairs(const double* p, const Index* index, Lanes& first, Lanes& second) {
  Pair q[kWidth];
  for (int k = 0; k < kWidth; ++k) q[k] = load_pair(p + 2 * static_cast<std::size_t>(index[k]));
#if REPOSE_LANES_WIDTH == 2
  first = __builtin_shufflevector(q[0], q[1], 0, 2);
  second = __builtin_shufflevector(q[0], q[1], 1, 3);
#elif REPOSE_LANES_WIDTH == 4
  typedef double Four __attribute__((vector_size(4 * sizeof(double))));
  const Four a = __builtin_shufflevector(q[0], q[1], 0, 1, 2, 3);
  const Four c = __builtin_shufflevector(q[2], q[3], 0, 1, 2, 3);
  first = __builtin_shufflevector(a, c, 0, 2, 4, 6);
  second = __builtin_shufflevector(a, c, 1, 3, 5, 7);
#elif REPOSE_LANES_WIDTH == 8
  typedef double Four __attribute__((vector_size(4 * sizeof(double))));
  const Four a0 = __builtin_shufflevector(q[0], q[1], 0, 1, 2, 3);
  const Four a1 = __builtin_shufflevector(q[2], q[3], 0, 1, 2, 3);
  const Four a2 = __builtin_shufflevector(q[4], q[5], 0, 1, 2, 3);
  const Four a3 = __builtin_shufflevector(q[6], q[7], 0, 1, 2, 3);
  const Lanes a = __builtin_shufflevector(a0, a1, 0, 1, 2, 3, 4, 5, 6, 7);
  const Lanes c = __builtin_shufflevector(a2, a3, 0, 1, 2, 3, 4, 5, 6, 7);
  first = __builtin_shufflevector(a, c, 0, 2, 4, 6, 8, 10, 12, 14);
  second = __builtin_shufflevector(a, c, 1, 3, 5, 7, 9, 11, 13, 15);
#else
#error "REPOSE_LANES_WIDTH must be 2, 4 or 8"
#endif
}
// Bit k set where lane k of the mask is: the lanes' sign bits in one instruction (movmskpd,
// vpmovq2m; GCC's builtins, which need no header). A loop over the lanes, which GCC does not
// recognize, costs a dozen instructions.
inline std::uint64_t lane_bits(Mask m) {
#if REPOSE_LANES_WIDTH == 2
  return static_cast<std::uint64_t>(__builtin_ia32_movmskpd((Lanes)m));
#elif REPOSE_LANES_WIDTH == 4
  return static_cast<std::uint64_t>(__builtin_ia32_movmskpd256((Lanes)m));
#elif REPOSE_LANES_WIDTH == 8
  typedef long long Quads __attribute__((vector_size(8 * sizeof(long long))));
  return static_cast<std::uint64_t>(__builtin_ia32_cvtq2mask512((Quads)m));
#endif
}
// Whether any lane of the mask is set.
inline bool any(Mask m) {
  return lane_bits(m) != 0;
}
// The inverse of store_pairs: p[0], p[2], ... into first, p[1], p[3], ... into second.
inline void load_pairs(const double* p, Lanes& first, Lanes& second) {
  const Lanes a = load(p);
  const Lanes c = load(p + kWidth);
#if REPOSE_LANES_WIDTH == 2
  first = __builtin_shufflevector(a, c, 0, 2);
  second = __builtin_shufflevector(a, c, 1, 3);
#elif REPOSE_LANES_WIDTH == 4
  first = __builtin_shufflevector(a, c, 0, 2, 4, 6);
  second = __builtin_shufflevector(a, c, 1, 3, 5, 7);
#elif REPOSE_LANES_WIDTH == 8
  first = __builtin_shufflevector(a, c, 0, 2, 4, 6, 8, 10, 12, 14);
  second = __builtin_shufflevector(a, c, 1, 3, 5, 7, 9, 11, 13, 15);
#endif
}
// The lanes of first and second interleaved into p[0 .. 2 kWidth): first[0], second[0],
// first[1], ... (the histories of consecutive entries).
inline void store_pairs(double* p, Lanes first, Lanes second) {
#if REPOSE_LANES_WIDTH == 2
  store(p, __builtin_shufflevector(first, second, 0, 2));
  store(p + 2, __builtin_shufflevector(first, second, 1, 3));
#elif REPOSE_LANES_WIDTH == 4
  store(p, __builtin_shufflevector(first, second, 0, 4, 1, 5));
  store(p + 4, __builtin_shufflevector(first, second, 2, 6, 3, 7));
#elif REPOSE_LANES_WIDTH == 8
  store(p, __builtin_shufflevector(first, second, 0, 8, 1, 9, 2, 10, 3, 11));
  store(p + 8, __builtin_shufflevector(first, second, 4, 12, 5, 13, 6, 14, 7, 15));
#endif
}
inline Lanes sqrt_lanes(Lanes a) {
  Lanes r;
  for (int k = 0; k < kWidth; ++k) r[k] = __builtin_sqrt(a[k]);  // correctly rounded
  return r;
}
inline Lanes abs_lanes(Lanes a) {
  Mask magnitude;
  for (int k = 0; k < kWidth; ++k) magnitude[k] = 0x7fffffffffffffffL;
  return (Lanes)((Mask)a & magnitude);
}
