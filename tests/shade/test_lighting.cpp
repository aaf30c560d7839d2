// The lighting formula at single points (q3d/shade/evaluate.hpp) against double, and its extremes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "shade_test_util.hpp"

using namespace q3d;
using namespace q3d::shade;
using shade_test::n14;
using shade_test::v16;

namespace {

struct rig {
    light_set<4> ls;
    material mat;
    lighting<4> lt;
    std::vector<std::uint16_t> storage;
    specular_table spec;
    explicit rig(int shininess = 32)
        : storage(specular_table::entries_for(recommended_specular_bits(shininess))) {
        mat.shininess = shininess;
        light d;
        d.vector = v16(0, 0, 1);
        (void)ls.add(d);
        EXPECT_EQ(prepare(ls, mat, 12, lt), status::ok);
        EXPECT_EQ(prepare_specular(spec, storage.data(), storage.size(), recommended_specular_bits(shininess),
                                   shininess),
                  status::ok);
    }
    void reprepare() {
        ASSERT_EQ(prepare(ls, mat, 12, lt), status::ok);
        ASSERT_EQ(prepare_specular(spec, storage.data(), storage.size(), recommended_specular_bits(mat.shininess),
                                   mat.shininess),
                  status::ok);
    }
    rgb_intensity at(vec3_n n, const std::int32_t* p = nullptr) const {
        static const std::int32_t zero[3] = {0, 0, 0};
        return light_at<all_features>(lt, spec, n, p ? p : zero);
    }
};

double ch(std::uint32_t v) { return v / 65536.0; }

// The formula in double for one directional light (V = +z) and the rig's material.
double expect_dir(const rig& r, int c, const double n[3], const double l[3]) {
    const double md[3] = {double(r.mat.diffuse.r), double(r.mat.diffuse.g), double(r.mat.diffuse.b)};
    const double ms[3] = {double(r.mat.specular.r), double(r.mat.specular.g), double(r.mat.specular.b)};
    const double ma[3] = {double(r.mat.ambient.r), double(r.mat.ambient.g), double(r.mat.ambient.b)};
    const double ln = std::sqrt(l[0] * l[0] + l[1] * l[1] + l[2] * l[2]);
    const double L[3] = {l[0] / ln, l[1] / ln, l[2] / ln};
    double H[3] = {L[0], L[1], L[2] + 1.0};
    const double hn = std::sqrt(H[0] * H[0] + H[1] * H[1] + H[2] * H[2]);
    for (double& h : H) h /= hn;
    const double ndl = n[0] * L[0] + n[1] * L[1] + n[2] * L[2];
    const double ndh = n[0] * H[0] + n[1] * H[1] + n[2] * H[2];
    const double gate = std::clamp(16.0 * ndl, 0.0, 1.0);  // light.hpp's specular gate
    const double s = ndh > 0 ? gate * std::pow(ndh, r.mat.shininess) : 0.0;
    return std::min(255.0, ma[c] + md[c] * std::max(0.0, ndl) + ms[c] * s);
}

} // namespace

TEST(ShadeSetup, RejectsBadInput) {
    light_set<2> ls;
    material m;
    lighting<2> lt;
    m.shininess = 0;
    EXPECT_EQ(prepare(ls, m, 12, lt), status::bad_argument);
    m.shininess = max_shininess + 1;
    EXPECT_EQ(prepare(ls, m, 12, lt), status::bad_argument);
    m.shininess = 32;
    light zero;
    zero.vector = v16(0, 0, 0);
    ASSERT_TRUE(ls.add(zero));
    EXPECT_EQ(prepare(ls, m, 12, lt), status::bad_argument);
    ls.count = 3;  // more than the capacity
    EXPECT_EQ(prepare(ls, m, 12, lt), status::bad_argument);
    EXPECT_EQ(prepare(light_set<2>{}, m, 15, lt), status::bad_argument);
    light_set<2> full;
    EXPECT_TRUE(full.add(light{}));
    EXPECT_TRUE(full.add(light{}));
    EXPECT_FALSE(full.add(light{}));  // the compile-time capacity
    EXPECT_EQ(full.count, 2);
    specular_table t;
    std::uint16_t buf[40];
    EXPECT_EQ(prepare_specular(t, buf, 40, 4, 8), status::bad_argument);  // bits below 5
    EXPECT_EQ(prepare_specular(t, buf, 40, 5, 0), status::bad_argument);
}

TEST(ShadeSetup, FeaturesFollowTheScene) {
    rig r;
    EXPECT_EQ(r.lt.features, feature_specular);
    r.mat.specular = {0, 0, 0};
    r.reprepare();
    EXPECT_EQ(r.lt.features, 0u);
    light p;
    p.kind = light_kind::point;
    p.vector = v16(1, 1, -1);
    ASSERT_TRUE(r.ls.add(p));
    r.ls.viewer = viewer_kind::local;
    r.reprepare();
    EXPECT_EQ(r.lt.features, feature_point_lights | feature_local_viewer);
}

// Normals of exactly +-1.0 along the light: full diffuse and the peak of the highlight.
TEST(ShadeLighting, AxisNormals) {
    rig r;
    const rgb_intensity up = r.at(n14(0, 0, 16384));
    const double n[3] = {0, 0, 1}, l[3] = {0, 0, 1};
    EXPECT_NEAR(ch(up.r), expect_dir(r, 0, n, l), 0.02);
    const rgb_intensity down = r.at(n14(0, 0, -16384));  // light behind the surface: ambient only
    EXPECT_NEAR(ch(down.r), r.mat.ambient.r, 0.01);
    EXPECT_NEAR(ch(down.g), r.mat.ambient.g, 0.01);
    const rgb_intensity side = r.at(n14(16384, 0, 0));  // grazing: N.L = 0, no diffuse, gated highlight
    EXPECT_NEAR(ch(side.b), r.mat.ambient.b, 0.01);
    const rgb_intensity neg = r.at(n14(-16384, 0, 0));
    EXPECT_EQ(neg.r, side.r);
}

// Grazing light and light just behind: continuous at N.L = 0 for diffuse, no highlight past it.
TEST(ShadeLighting, GrazingAndBehind) {
    rig r;
    for (int z = -40; z <= 40; ++z) {
        const double a = z * 1e-4;  // radians around the terminator
        const double n[3] = {std::cos(a), 0, std::sin(a)}, l[3] = {0, 0, 1};
        const vec3_n nn = n14(int(std::lround(n[0] * 16384)), 0, int(std::lround(n[2] * 16384)));
        const double nd[3] = {nn.x.raw() / 16384.0, 0, nn.z.raw() / 16384.0};
        const rgb_intensity I = r.at(nn);
        EXPECT_NEAR(ch(I.r), expect_dir(r, 0, nd, l), 0.05) << "angle " << a;
        if (nn.z.raw() <= 0) {
            EXPECT_NEAR(ch(I.r), r.mat.ambient.r, 0.01);
        }
    }
}

// Shininess 1 and the maximum, over a sweep of normals: error against double at the same quantised
// normal (measured max printed: 0.08 LSB at every n; 1 - |N - H|^2 / 2 near the highlight keeps the
// q2_14 lengths' errors out of t, evaluate.hpp half_dot_t20).
TEST(ShadeLighting, ShininessExtremesAgainstDouble) {
    std::mt19937 rng(shade_test::seed("ShininessExtremesAgainstDouble"));
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int n : {1, 2, 8, 32, 128, 256, max_shininess}) {
        rig r(n);
        double worst = 0.0;
        for (int i = 0; i < 20000; ++i) {
            double v[3] = {u(rng) * 0.3, u(rng) * 0.3, 1.0};
            if (i % 2) v[2] = u(rng);
            const double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
            const vec3_n q = n14(int(std::lround(v[0] / len * 16384)), int(std::lround(v[1] / len * 16384)),
                                 int(std::lround(v[2] / len * 16384)));
            // Compare against double at the quantised normal: only the formula's arithmetic is measured.
            const double qn[3] = {q.x.raw() / 16384.0, q.y.raw() / 16384.0, q.z.raw() / 16384.0};
            const double ql = std::sqrt(qn[0] * qn[0] + qn[1] * qn[1] + qn[2] * qn[2]);
            const double nd[3] = {qn[0] / ql, qn[1] / ql, qn[2] / ql}, l[3] = {0, 0, 1};
            const rgb_intensity I = r.at(q);
            worst = std::max(worst, std::fabs(ch(I.r) - expect_dir(r, 0, nd, l)));
        }
        std::printf("shininess %4d: max |lib - double| = %.3f LSB\n", n, worst);
        EXPECT_LE(worst, 0.1) << "shininess " << n;
    }
}

// half_dot_t20 against the exact N.H of the unit vectors that the kernels' normalisation rounds
// (unit_of from 2^28-scale vectors, as an interpolated normal and a setup H arrive): near the peak
// (t >= 1 - 1/64) 1 - |n - h|^2 / 2 errs in proportion to |n - h|, the rounded dot product by the
// q2_14 lengths' errors whatever the angle. Measured maxima printed; the bounds are those plus ~10 %.
TEST(ShadeLighting, HalfDotNearThePeakIsExactToFirstOrder) {
    const std::int32_t near = shade::near_peak_t20_for(1024);  // t >= 1 - 1/64, n = 1024's near-peak band
    std::mt19937 rng(shade_test::seed("ShadeLighting.HalfDotNearThePeakIsExactToFirstOrder"));
    std::normal_distribution<double> g(0.0, 1.0);
    std::uniform_real_distribution<double> angle(0.0, 0.18);
    double worst_near = 0, worst_dot = 0, worst_far = 0;
    for (int i = 0; i < 200000; ++i) {
        double w[3] = {g(rng), g(rng), g(rng)}, a[3] = {g(rng), g(rng), g(rng)};
        const double wl = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
        for (double& c : w) c /= wl;
        const double aw = a[0] * w[0] + a[1] * w[1] + a[2] * w[2];
        for (int c = 0; c < 3; ++c) a[c] -= aw * w[c];
        const double al = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
        const double th = i % 4 == 0 ? angle(rng) * 10.0 : angle(rng);  // a quarter far from the peak
        double u[3];
        for (int c = 0; c < 3; ++c) u[c] = std::cos(th) * w[c] + std::sin(th) * a[c] / al;
        auto rounded = [](const double* v) {
            return shade::detail::unit_of_i32(std::int32_t(std::lround(v[0] * (1 << 28))),
                                              std::int32_t(std::lround(v[1] * (1 << 28))),
                                              std::int32_t(std::lround(v[2] * (1 << 28))));
        };
        const q3d::detail::unit_i32 n = rounded(u), h = rounded(w);
        const double exact = std::cos(th) * double(1 << 20);
        const std::int32_t t = shade::detail::half_dot_t20(n, h, near);
        const double err = std::fabs(t - exact);
        const double dot = std::fabs(((shade::detail::dot_i32(n, h) + 128) >> 8) - exact);
        if (t >= near) {
            worst_near = std::max(worst_near, err);
            worst_dot = std::max(worst_dot, dot);
        } else {
            worst_far = std::max(worst_far, err);
        }
    }
    std::printf("half_dot_t20 error (2^-20 units): near the peak %.2f (the dot product there %.2f), elsewhere %.2f\n",
                worst_near, worst_dot, worst_far);
    EXPECT_LE(worst_near, 24.0);  // measured 21.0 (the rounded dot product: 129.5)
    EXPECT_LE(worst_far, 135.0);  // measured 119.7
    EXPECT_LT(worst_near * 4, worst_dot);
}

// Many lights: the sum saturates at 255 and never wraps.
TEST(ShadeLighting, ManyLightsSaturate) {
    light_set<16> ls;
    for (int i = 0; i < 16; ++i) {
        light l;
        l.vector = v16(0.01 * i, 0, 1);
        l.color = {255, 255, 255};
        ASSERT_TRUE(ls.add(l));
    }
    material m;
    m.ambient = m.diffuse = m.specular = {255, 255, 255};
    m.shininess = 1;
    lighting<16> lt;
    ASSERT_EQ(prepare(ls, m, 12, lt), status::ok);
    std::vector<std::uint16_t> st(specular_table::entries_for(8));
    specular_table spec;
    ASSERT_EQ(prepare_specular(spec, st.data(), st.size(), 8, 1), status::ok);
    const std::int32_t p[3] = {0, 0, 0};
    const rgb_intensity I = light_at<feature_specular>(lt, spec, n14(0, 0, 16384), p);
    EXPECT_EQ(I.r, intensity_full);
    EXPECT_EQ(I.g, intensity_full);
    EXPECT_EQ(channel_of(I.b), 255u);
    EXPECT_EQ(pack<rgb565>(I), rgb565::from_rgb8(255, 255, 255));
}

// A point light at the surface point itself (inside the mesh): L is the zero vector, which
// normalises to +z; defined, no UB, within range.
TEST(ShadeLighting, PointLightAtTheSurface) {
    rig r;
    light p;
    p.kind = light_kind::point;
    p.vector = v16(0.5, -0.25, -3);
    r.ls.count = 0;
    ASSERT_TRUE(r.ls.add(p));
    r.reprepare();
    const std::int32_t at[3] = {r.lt.point[0].p[0], r.lt.point[0].p[1], r.lt.point[0].p[2]};
    const rgb_intensity I = r.at(n14(0, 16384, 0), at);
    EXPECT_LE(I.r, intensity_full);
    EXPECT_GE(ch(I.r), r.mat.ambient.r - 0.01);
    // Just off the point, on the lit side: full diffuse (N = L).
    const std::int32_t below[3] = {at[0], at[1] - 4096, at[2]};
    const rgb_intensity J = r.at(n14(0, 16384, 0), below);
    const double n[3] = {0, 1, 0}, l[3] = {0, 1, 0};
    (void)n;
    (void)l;
    EXPECT_NEAR(ch(J.g), std::min(255.0, r.mat.ambient.g + r.mat.diffuse.g * 1.0 +
                                             r.mat.specular.g * std::pow(std::sqrt(0.5), r.mat.shininess)),
                0.1);
}

// specular_lookup against pow over every third 2^-20 input at 12 bits and at the recommended bits:
// the measured bound per n (printed; docs/shading.md).
TEST(ShadeSpecular, TableErrorAgainstPow) {
    for (int n : {1, 8, 32, 128, 256, 1024}) {
      for (int bits : {12, recommended_specular_bits(n)}) {
        std::vector<std::uint16_t> st(specular_table::entries_for(bits));
        specular_table t;
        ASSERT_EQ(prepare_specular(t, st.data(), st.size(), bits, n), status::ok);
        double worst = 0.0;
        for (std::uint32_t x = 0; x <= (1u << 20); x += 3)
            worst = std::max(worst, std::fabs(specular_lookup(t, x) / 32768.0 - std::pow(x / 1048576.0, n)));
        std::printf("t^%d, %d-bit table, 2^-20 input: max error %.3g of full scale (%.3f LSB at 255)\n", n, bits,
                    worst, worst * 255);
        if (bits == recommended_specular_bits(n) || n <= 128) {
            EXPECT_LE(worst * 255, 0.06) << n;
        }
        EXPECT_EQ(specular_lookup(t, 1u << 20), 32768u);
        EXPECT_EQ(specular_lookup(t, 0xFFFFFFFFu), 32768u);  // saturates
      }
    }
}

// unit_of over boundary values: unit length within 2 LSB of q2_14, never outside [-1, 1].
TEST(ShadeLighting, UnitOfBoundaries) {
    const std::int32_t vals[] = {0, 1, -1, 2, 32767, -32767, 32768, 65535, 1 << 30, -(1 << 30), INT32_MAX, INT32_MIN + 1, 12345678};
    for (std::int32_t x : vals)
        for (std::int32_t y : vals)
            for (std::int32_t z : vals) {
                const vec3_n u = q3d::shade::detail::unit_of(x, y, z);
                const double l = std::sqrt(double(u.x.raw()) * u.x.raw() + double(u.y.raw()) * u.y.raw() +
                                           double(u.z.raw()) * u.z.raw());
                if (x == 0 && y == 0 && z == 0) {
                    EXPECT_EQ(u, normal_default);
                } else {
                    EXPECT_NEAR(l, 16384.0, 3.0) << x << " " << y << " " << z;
                }
            }
}

namespace {
// unit_of as it was before its CLZ-free fast path: clz32 for the shift, shr_round32 and the general
// normalize_n (clamp included). The fast path must give the same bits for every input.
vec3_n unit_of_reference(std::int32_t x, std::int32_t y, std::int32_t z) {
    const std::uint32_t m = abs_u32(x) | abs_u32(y) | abs_u32(z);
    const int s = 32 - clz32(m) - 15;
    using q3d::shade::detail::shr_round32;
    return normalize_n(shr_round32(x, s), shr_round32(y, s), shr_round32(z, s));
}
void expect_same_unit(std::int32_t x, std::int32_t y, std::int32_t z) {
    ASSERT_EQ(q3d::shade::detail::unit_of(x, y, z), unit_of_reference(x, y, z)) << x << " " << y << " " << z;
}
} // namespace

// Bit identity of unit_of with the reference: every 16-bit x against boundary y and z at the
// shifts around the ladder's (so the clamp of a component rounded to 2^15 is met), and a seeded sweep of interpolated
// normals and of arbitrary vectors.
TEST(ShadeLighting, UnitOfMatchesReference) {
    const std::int32_t others[] = {0, -1, 16384, -32768, 65535, INT32_MIN};
    for (int sh : {0, 1, 8, 13, 14, 15, 16})
        for (std::int32_t x = -32768; x <= 32767; ++x)
            for (std::int32_t y : others) {
                const std::int32_t xs = static_cast<std::int32_t>(static_cast<std::uint32_t>(x) << sh);
                expect_same_unit(xs, y, 7);
                expect_same_unit(y, xs + (sh > 0 ? (1 << (sh - 1)) - 1 : 0), xs);  // just below a rounding tie
                expect_same_unit(static_cast<std::int32_t>(0u - static_cast<std::uint32_t>(xs)), 3, y);
            }
    const std::uint64_t seed = shade_test::seed("ShadeLighting.UnitOfMatchesReference");
    std::uint64_t state = seed;
    auto next = [&state] {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        return static_cast<std::uint32_t>(state >> 32);
    };
    for (int i = 0; i < 1000000; ++i) {
        // An interpolated unit normal (q2_14 << 16 plus a fraction), and an arbitrary int32 vector.
        auto c = [&] { return static_cast<std::int32_t>((next() % 32769u) - 16384u) * 65536 + static_cast<std::int32_t>(next() & 0xFFFFu); };
        expect_same_unit(c(), c(), c());
        expect_same_unit(static_cast<std::int32_t>(next()), static_cast<std::int32_t>(next()), static_cast<std::int32_t>(next()) >> (next() & 31));
    }
}

namespace {
// specular_lookup as it was before specular_reader: shift and last computed at every call.
std::uint32_t specular_lookup_reference(const specular_table& tab, std::uint32_t t20) {
    t20 = t20 < (1u << 20) ? t20 : (1u << 20);
    const int s = 20 - tab.bits();
    const std::uint32_t last = (1u << tab.bits()) - 1u;
    const std::uint32_t i = (t20 >> s) < last ? (t20 >> s) : last;
    const std::uint32_t f = t20 - (i << s);
    const std::uint32_t a = tab.entries()[i], b = tab.entries()[i + 1];
    return a + (((b - a) * f + ((1u << s) >> 1)) >> s);
}
} // namespace

// The reader's lookups against the reference: every 2^-20 input and the saturated ones, every table
// size, three exponents; the signed form against max(0, t) from -2^21 to 2^21.
TEST(ShadeSpecular, ReaderMatchesReference) {
    for (int n : {1, 32, 1024})
        for (int bits = min_specular_bits; bits <= max_specular_bits; ++bits) {
            std::vector<std::uint16_t> st(specular_table::entries_for(bits));
            specular_table t;
            ASSERT_EQ(prepare_specular(t, st.data(), st.size(), bits, n), status::ok);
            const specular_reader r = reader_of(t);
            for (std::uint32_t x = 0; x <= (1u << 20) + 2; ++x)
                ASSERT_EQ(specular_lookup(r, x), specular_lookup_reference(t, x)) << n << " " << bits << " " << x;
            for (std::uint32_t x : {1u << 21, 0x7FFFFFFFu, 0x80000000u, 0xFFFFFFFFu})
                ASSERT_EQ(specular_lookup(r, x), specular_lookup_reference(t, x)) << x;
            for (std::int32_t x = -(1 << 21); x <= (1 << 21); x += 7)
                ASSERT_EQ(specular_lookup_signed(r, x),
                          specular_lookup_reference(t, x > 0 ? static_cast<std::uint32_t>(x) : 0u)) << x;
            for (std::int32_t x : {INT32_MIN, -1, 0, (1 << 20) - 1, 1 << 20, INT32_MAX})
                ASSERT_EQ(specular_lookup_signed(r, x),
                          specular_lookup_reference(t, x > 0 ? static_cast<std::uint32_t>(x) : 0u)) << x;
        }
}

namespace {
template <class F>
void expect_pack_biased_matches() {
    // Each channel's 8.16 value from 0 to 2^26 (saturated far beyond full scale), the others fixed.
    for (std::uint32_t v = 0; v <= (1u << 26); v += 37) {
        for (int c = 0; c < 3; ++c) {
            rgb_intensity i{0x123456u, 0xABCDEFu, 0x7F8000u};
            (c == 0 ? i.r : c == 1 ? i.g : i.b) = v;
            const rgb_intensity b{i.r + channel_round, i.g + channel_round, i.b + channel_round};
            ASSERT_TRUE(pack_biased<F>(b) == pack<F>(saturated(i))) << c << " " << v;
        }
    }
}
} // namespace

// pack_biased(v + 2^15) == pack(saturate(v)) for every format, and for every value of an 8-bit channel
// (each rounding boundary +-1) and a dense sweep beyond full scale.
TEST(ShadeLighting, PackBiasedMatchesPack) {
    expect_pack_biased_matches<rgb565>();
    expect_pack_biased_matches<rgb565_be>();
    expect_pack_biased_matches<rgb888>();
    expect_pack_biased_matches<rgb666>();
    expect_pack_biased_matches<gray8>();
    for (std::uint32_t c8 = 0; c8 <= 256; ++c8)
        for (std::int32_t d : {-1, 0, 1}) {
            const std::uint32_t v = (c8 << 16) - (1u << 15) + static_cast<std::uint32_t>(d);
            if (c8 == 0) continue;  // below 0 (v = 0 is in the sweep above)
            const rgb_intensity i{v, v, v}, b{v + channel_round, v + channel_round, v + channel_round};
            ASSERT_TRUE(pack_biased<rgb565>(b) == pack<rgb565>(saturated(i))) << v;
            ASSERT_TRUE(pack_biased<rgb888>(b) == pack<rgb888>(saturated(i))) << v;
        }
}

namespace {
// The per-point formula of directional lights written plainly, without the per-draw
// pixel_lighting: every light's terms added, t = N.H rounded (1 - |N - H|^2 / 2 from t >= 1 - 16 / n
// when n >= 128), the specular gate as a factor (16 N.L below 1/16), the rounding shifts as
// shr_round32. The reference light_at and the fast path must both equal.
std::int32_t shr_round_reference(std::int32_t v, int s) { return (v >> s) + ((v >> (s - 1)) & 1); }
template <unsigned F, int N>
rgb_intensity light_at_reference(const lighting<N>& lt, const specular_table& spec, vec3_n n) {
    rgb_intensity acc{lt.ambient[0], lt.ambient[1], lt.ambient[2]};
    auto dot = [](vec3_n a, vec3_n b) {
        return std::int32_t(a.x.raw()) * b.x.raw() + std::int32_t(a.y.raw()) * b.y.raw() + std::int32_t(a.z.raw()) * b.z.raw();
    };
    if constexpr ((F & feature_two_sided) != 0) {
        if (dot(n, normal_default) < 0)
            n = {q2_14::from_raw(static_cast<std::int16_t>(-n.x.raw())), q2_14::from_raw(static_cast<std::int16_t>(-n.y.raw())),
                 q2_14::from_raw(static_cast<std::int16_t>(-n.z.raw()))};
    }
    for (int i = 0; i < lt.dir_count; ++i) {
        const light_term& t = lt.dir[i];
        const std::int32_t ndl = dot(n, t.l);
        const std::uint32_t d = static_cast<std::uint32_t>(std::clamp(shr_round_reference(ndl, 13), 0, 32768));
        acc.r += (t.kd[0] * d) >> 7;
        acc.g += (t.kd[1] * d) >> 7;
        acc.b += (t.kd[2] * d) >> 7;
        if constexpr ((F & feature_specular) != 0) {
            std::int32_t t20 = shr_round_reference(dot(n, t.h), 8);
            const std::uint32_t n_exp = spec.exponent();  // the near-peak form from 1 - 16 / n, n >= 128
            if (n_exp >= 128 && t20 >= (1 << 20) - std::int32_t((1u << 24) / n_exp)) {
                const std::int32_t dx = n.x.raw() - t.h.x.raw(), dy = n.y.raw() - t.h.y.raw(), dz = n.z.raw() - t.h.z.raw();
                t20 = (1 << 20) - shr_round_reference(dx * dx + dy * dy + dz * dz, 9);
            }
            t20 = std::clamp(t20, 0, 1 << 20);
            std::uint32_t s = specular_lookup_reference(spec, static_cast<std::uint32_t>(t20)) * (ndl > 0 ? 1u : 0u);
            if (d < 2048) s = (s * d) >> 11;
            acc.r += (t.ks[0] * s) >> 7;
            acc.g += (t.ks[1] * s) >> 7;
            acc.b += (t.ks[2] * s) >> 7;
        }
    }
    return saturated(acc);
}

// light_sum_px (pixel_lighting, the kernels' fast path) against light_at, and both against the
// reference formula, over random unit normals.
template <unsigned F, int N>
void expect_sum_px_matches(const lighting<N>& lt, const specular_table& spec, std::uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_int_distribution<std::int32_t> c(-16384, 16384);
    const pixel_lighting<N> pl0 = pixel_lighting_of(lt, spec, 0u), pl1 = pixel_lighting_of(lt, spec, channel_round);
    const std::int32_t p[3] = {0, 0, 0};
    for (int i = 0; i < 200000; ++i) {
        const vec3_n n = q3d::shade::detail::unit_of(c(rng) * 4096, c(rng) * 4096, c(rng) * (1 << (i & 15)));
        const rgb_intensity want = light_at<F>(lt, spec, n, p);
        const rgb_intensity ref = light_at_reference<F>(lt, spec, n);
        ASSERT_TRUE(want.r == ref.r && want.g == ref.g && want.b == ref.b) << i;
        const q3d::detail::unit_i32 u{n.x.raw(), n.y.raw(), n.z.raw()};
        const rgb_intensity got = saturated(light_sum_px<F>(pl0, u));
        ASSERT_EQ(got.r, want.r) << i;
        ASSERT_EQ(got.g, want.g) << i;
        ASSERT_EQ(got.b, want.b) << i;
        ASSERT_TRUE(pack_biased<rgb565>(light_sum_px<F>(pl1, u)) == pack<rgb565>(want)) << i;
    }
}
} // namespace

// The fast path gives light_at's bits: one to four directional lights (coloured, saturating), with and
// without specular and two-sided lighting, shininess 1, 32 and 1024.
TEST(ShadeLighting, PixelLightingMatchesLightAt) {
    const std::uint32_t seed = shade_test::seed("ShadeLighting.PixelLightingMatchesLightAt");
    for (int shin : {1, 32, 1024})
        for (int count = 1; count <= 4; ++count) {
            rig r(shin);
            r.ls.count = 0;
            const std::int32_t dirs[4][3] = {{0, 0, 1}, {1, 1, 1}, {-3, 1, 2}, {0, -1, -4}};
            for (int k = 0; k < count; ++k) {
                light d;
                d.vector = v16(dirs[k][0], dirs[k][1], dirs[k][2]);
                d.color = rgb8{static_cast<std::uint8_t>(255 - 40 * k), 200, static_cast<std::uint8_t>(60 * k)};
                ASSERT_TRUE(r.ls.add(d));
            }
            r.reprepare();
            expect_sum_px_matches<feature_specular>(r.lt, r.spec, seed + shin + count);
            expect_sum_px_matches<0u>(r.lt, r.spec, seed + 2 * shin + count);
            expect_sum_px_matches<feature_specular | feature_two_sided>(r.lt, r.spec, seed + 3 * shin + count);
        }
}
