#pragma once
// The one neighbour iteration of the method. Every pair pass is
//
//   for each particle i (shared out by the execution policy):
//       decode i's neighbours; evaluate the kernel over them (vectorised);
//       for each neighbour j: every term of the pass adds its pair contribution;
//       every term finishes i (writes its result)
//
// and is written here once: a pass is only the list of its terms (pairTerms.H and the
// models' headers). A term is a small functor named after its formula:
//
//   struct SomeTerm
//   {
//       static constexpr int sums = 2;            // accumulators per particle
//       struct Local { void start(double* s) const; void pair(double* s, const Pair& p) const; };
//       Local at(std::size_t i) const;            // i's values, read once per particle
//       void finish(std::size_t i, const double* s, const CorrectionMatrix& L) const;
//   };
//
// A model that is off is a term with sums = 0 and empty functions, or is left out of
// the list: the loop text has no option test. The kernel gradient correction is the
// pass's first argument: its moments are summed with the terms and L_i is handed to
// every term's finish (the identity, at no cost, without the correction).
//
// No allocation: the decoded neighbours and the kernel values live in a buffer on the
// stack of the thread (NeighbourList::maxNeighbours entries).

#include <array>
#include <cmath>
#include <cstdint>
#include <tuple>
#include <utility>

#include "gradientCorrection.H"
#include "neighbourList.H"

namespace swf {

// Execution policies: how a pass shares its particles out. One policy today (OpenMP,
// static: the results do not depend on the thread count, since each i writes only i).
struct OpenMPStatic
{
    template<class Body>
    static void forEach(std::size_t n, Body&& body)
    {
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i) body(i);
    }
};

// A pair as the terms see it (r_ij = r_i - r_j).
struct Pair
{
    std::uint32_t j;
    double ex, ez, r2;
    double W;       // W_ij, when the pass asked for kernel values
    double F;       // (dW/dr)/r_ij: grad_i W_ij = F r_ij
};

// Which kernel values a pass needs: value is W(r_ij) alone, gradient is F with r_ij
// guarded against coincident particles, valueAndGradient both (guarded).
enum class KernelValues { none, value, gradient, valueAndGradient };

// The neighbours of one particle, decoded, and the kernel over them.
struct ParticleNeighbours
{
    std::size_t i = 0;
    int count = 0;
    std::uint32_t js[NeighbourList::maxNeighbours];
    double W[NeighbourList::maxNeighbours];
    double Fbuffer[NeighbourList::maxNeighbours];
    const double* F = Fbuffer;        // the buffer, or i's slice of a pair cache

    // W and F of every pair (vectorised; r gets 1e-12 h so that coincident particles
    // give a finite value). `store`, when not null, receives F (the pair cache).
    template<KernelValues What, class Kernel>
    void evaluate(const Kernel& kernel, const double* __restrict x, const double* __restrict z,
                  double* __restrict store = nullptr)
    {
        if constexpr (What == KernelValues::none) return;
        else if constexpr (What == KernelValues::value)
        {
            const double xi = x[i], zi = z[i];
            double* __restrict Wo = W;
            const std::uint32_t* __restrict j = js;
#pragma omp simd
            for (int k = 0; k < count; ++k)
            {
                const double ex = xi - x[j[k]], ez = zi - z[j[k]];
                Wo[k] = kernel.W(std::sqrt(ex * ex + ez * ez));
            }
        }
        else
        {
            const double xi = x[i], zi = z[i], rTiny = 1e-12 * kernel.h;
            double* __restrict Fo = store ? store : Fbuffer;
            double* __restrict Wo = W;
            const std::uint32_t* __restrict j = js;
#pragma omp simd
            for (int k = 0; k < count; ++k)
            {
                const double ex = xi - x[j[k]], ez = zi - z[j[k]];
                double w, f;
                kernel.evaluate(std::sqrt(ex * ex + ez * ez) + rTiny, w, f);
                Fo[k] = f;
                if constexpr (What == KernelValues::valueAndGradient) Wo[k] = w;
            }
            F = Fo;
        }
    }
    // F read from a pair cache filled by an earlier pass.
    void useCached(const double* cacheSlice) { F = cacheSlice; }
};

namespace detail {

template<class... Terms>
constexpr int totalSums()
{
    return (0 + ... + Terms::sums);
}

// Where each term's accumulators start in the pass's array.
template<class... Terms>
constexpr std::array<int, sizeof...(Terms)> sumOffsets()
{
    std::array<int, sizeof...(Terms)> o{};
    int at = 0, k = 0;
    ((o[k++] = at, at += Terms::sums), ...);
    return o;
}

template<class Locals, std::size_t... I>
inline void startAll(const Locals& l, double* s, const int* off, std::index_sequence<I...>)
{
    (std::get<I>(l).start(s + off[I]), ...);
}

template<class Locals, std::size_t... I>
inline void pairAll(const Locals& l, double* s, const int* off, const Pair& p, std::index_sequence<I...>)
{
    (std::get<I>(l).pair(s + off[I], p), ...);
}

// s[0..N) += the sums over the count pairs of `contribution(k, t)`, which adds pair k's
// N contributions to t (zeroed). In two loops that GCC 12 vectorises: the contributions
// of every pair, stored term by term, then one `omp simd` sum per term. A single loop
// with an `omp simd reduction(+ : s[:N])` over the array stays scalar in GCC 12 (its
// per-lane copies of s fix a vector length at which the double gathers have no vector
// type), and so does the first loop under `omp simd`, which gives t per-lane copies too:
// it is left to the auto-vectoriser (ivdep: c is this function's own). The order of the
// sums is the vector lanes', then the lanes in turn.
template<int N, class Contribution>
inline void addPairSums(double* __restrict s, const int count, Contribution&& contribution)
{
    alignas(64) double c[N][NeighbourList::maxNeighbours];
#pragma GCC ivdep
    for (int k = 0; k < count; ++k)
    {
        double t[N] = {};
        contribution(k, t);
        for (int m = 0; m < N; ++m) c[m][k] = t[m];
    }
    for (int m = 0; m < N; ++m)
    {
        double sum = 0;
#pragma omp simd reduction(+ : sum)
        for (int k = 0; k < count; ++k) sum += c[m][k];
        s[m] += sum;
    }
}

} // namespace detail

// Sums the terms over the neighbourhood of nb.i and finishes them. `Vectorised`: the
// pair loop is an `omp simd` reduction (terms must be branch-free; the order of the sums
// is then the vector lanes'); otherwise the pairs are added in neighbour order.
template<bool Vectorised, class Correction, class... Terms>
inline void sumPairs(const ParticleNeighbours& nb, const double* __restrict x, const double* __restrict z,
                     const Correction& correction, const Terms&... terms)
{
    constexpr int N = detail::totalSums<Correction, Terms...>();
    const std::size_t i = nb.i;
    auto locals = std::make_tuple(correction.at(i), terms.at(i)...);
    double s[N > 0 ? N : 1];
    static constexpr auto off = detail::sumOffsets<Correction, Terms...>();
    constexpr auto all = std::make_index_sequence<1 + sizeof...(Terms)>{};
    detail::startAll(locals, s, off.data(), all);
    const double xi = x[i], zi = z[i];
    const std::uint32_t* __restrict js = nb.js;
    const double* __restrict W = nb.W;
    const double* __restrict F = nb.F;
    const int count = nb.count;
    if constexpr (Vectorised && N > 0)
        detail::addPairSums<N>(s, count, [&](int k, double* t) {
            const std::uint32_t j = js[k];
            const double ex = xi - x[j], ez = zi - z[j];
            detail::pairAll(locals, t, off.data(), Pair{j, ex, ez, ex * ex + ez * ez, W[k], F[k]}, all);
        });
    else
        for (int k = 0; k < count; ++k)
        {
            const std::uint32_t j = js[k];
            const double ex = xi - x[j], ez = zi - z[j];
            detail::pairAll(locals, s, off.data(), Pair{j, ex, ez, ex * ex + ez * ez, W[k], F[k]}, all);
        }

    const CorrectionMatrix L = correction.finish(i, s);
    [&]<std::size_t... I>(std::index_sequence<I...>) {
        (terms.finish(i, s + off[I + 1], L), ...);
    }(std::make_index_sequence<sizeof...(Terms)>{});
}

// As sumPairs<true>, with the kernel evaluated inside the same vectorised loop (value and
// gradient factor, r guarded as in evaluate()), F stored to `Fout` (a pair cache's slice,
// or nb.Fbuffer): the kernel-sum pass, which needs every pair's kernel and nothing
// decoded before. Fout is the caller's, not chosen here: GCC 12 leaves the loop scalar
// when the pointer it stores through is a conditional of this function.
template<class Kernel, class Correction, class... Terms>
inline void sumPairsEvaluating(ParticleNeighbours& nb, const Kernel& kernel, const double* __restrict x,
                               const double* __restrict z, double* __restrict Fout, const Correction& correction,
                               const Terms&... terms)
{
    constexpr int N = detail::totalSums<Correction, Terms...>();
    const std::size_t i = nb.i;
    auto locals = std::make_tuple(correction.at(i), terms.at(i)...);
    double s[N > 0 ? N : 1];
    static constexpr auto off = detail::sumOffsets<Correction, Terms...>();
    constexpr auto all = std::make_index_sequence<1 + sizeof...(Terms)>{};
    detail::startAll(locals, s, off.data(), all);
    const double xi = x[i], zi = z[i], rTiny = 1e-12 * kernel.h;
    const std::uint32_t* __restrict js = nb.js;
    const int count = nb.count;
    detail::addPairSums<N>(s, count, [&](int k, double* t) {
        const std::uint32_t j = js[k];
        const double ex = xi - x[j], ez = zi - z[j];
        const double r2 = ex * ex + ez * ez;
        double w, f;
        kernel.evaluate(std::sqrt(r2) + rTiny, w, f);
        Fout[k] = f;
        detail::pairAll(locals, t, off.data(), Pair{j, ex, ez, r2, w, f}, all);
    });
    const CorrectionMatrix L = correction.finish(i, s);
    [&]<std::size_t... I>(std::index_sequence<I...>) {
        (terms.finish(i, s + off[I + 1], L), ...);
    }(std::make_index_sequence<sizeof...(Terms)>{});
}

// The driver: body(nb) for every particle i with selected(i), its neighbours decoded
// into nb; the others are not decoded (a pass over a few particles pays for those only).
template<class Policy = OpenMPStatic, class Body, class Selected>
void forEachNeighbourhood(const NeighbourList& nl, std::size_t n, Body&& body, Selected&& selected)
{
    Policy::forEach(n, [&](std::size_t i) {
        if (!selected(i)) return;
        ParticleNeighbours nb;
        nb.i = i;
        nb.count = nl.gather(i, nb.js);
        body(nb);
    });
}

template<class Policy = OpenMPStatic, class Body>
void forEachNeighbourhood(const NeighbourList& nl, std::size_t n, Body&& body)
{
    forEachNeighbourhood<Policy>(nl, n, std::forward<Body>(body), [](std::size_t) { return true; });
}

} // namespace swf
