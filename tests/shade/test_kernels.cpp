// The span kernels on hand-made spans: k = 0 equals phong, the segment end points equal phong's
// pixels along the longest span (no drift), short spans, the largest k, depth, gouraud rounding.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "shade_test_util.hpp"

using namespace q3d;
using namespace q3d::shade;
using shade_test::row_target;
using shade_test::v16;

namespace {

constexpr unsigned F = feature_specular | feature_point_lights;
// The longest span the rasterizer hands out: a viewport is at most max_coord_range(4) = 8192 wide.
const int longest_span = max_coord_range(min_sub_bits);

struct scene {
    light_set<4> ls;
    material mat;
    lighting<4> lt;
    std::vector<std::uint16_t> storage = std::vector<std::uint16_t>(specular_table::entries_for(12));
    specular_table spec;
    explicit scene(int n = 64) {
        light d;
        d.vector = v16(-1, 1, 1);
        (void)ls.add(d);
        light p;
        p.kind = light_kind::point;
        p.vector = v16(1.5, 1, -1.5);
        (void)ls.add(p);
        mat.shininess = n;
        EXPECT_EQ(prepare(ls, mat, 12, lt), status::ok);
        EXPECT_EQ(prepare_specular(spec, storage.data(), storage.size(), 12, n), status::ok);
    }
};

// A span of n pixels from normal a to normal b (q2_14 ints) across positions pa..pb (q4_12 ints).
span<6> make_span(int n, const int a[3], const int b[3], const int pa[3], const int pb[3], int x0 = 0) {
    span<6> s{};
    s.y = 0;
    s.x0 = x0;
    s.x1 = x0 + n;
    s.z = 1000u << 16;
    s.dz = 0;
    const int d = n > 1 ? n - 1 : 1;
    for (int c = 0; c < 3; ++c) {
        s.v[c] = a[c] * 65536;
        s.dv[c] = static_cast<std::int32_t>(std::lround((b[c] - a[c]) * 65536.0 / d));
        s.v[3 + c] = pa[c] * 65536;
        s.dv[3 + c] = static_cast<std::int32_t>(std::lround((pb[c] - pa[c]) * 65536.0 / d));
    }
    return s;
}

template <partial_segment P = partial_segment::reciprocal>
std::vector<rgb888> run_combined(const scene& sc, const span<6>& s, int k, int width) {
    row_target t(width);
    combined_shader<row_target, no_depth, F, 4, P> sh(t, nullptr, sc.lt, sc.spec, k);
    sh(s);
    return t.px;
}

std::vector<rgb888> run_phong(const scene& sc, const span<6>& s, int width) {
    row_target t(width);
    phong_shader<row_target, no_depth, F, 4> sh(t, nullptr, sc.lt, sc.spec);
    sh(s);
    return t.px;
}

const int na[3] = {-12000, 3000, 10000}, nb[3] = {12000, -2000, 10500};
const int pa[3] = {-4096, 0, -12288}, pb[3] = {4096, 400, -12000};

} // namespace

TEST(ShadeKernels, CombinedK0IsPhong) {
    scene sc;
    std::mt19937 rng(shade_test::seed("CombinedK0IsPhong"));
    std::uniform_int_distribution<int> c(-16384, 16384), len(1, 300);
    for (int i = 0; i < 300; ++i) {
        const int a[3] = {c(rng), c(rng), c(rng)}, b[3] = {c(rng), c(rng), c(rng)};
        const span<6> s = make_span(len(rng), a, b, pa, pb);
        EXPECT_EQ(run_combined(sc, s, 0, 300), run_phong(sc, s, 300)) << "span " << i;
    }
}

// Drift: along the longest span the normal at every segment end is the rasterizer's v + i*dv
// exactly, so the end pixels equal phong's bit for bit; in between the linear ramp stays within
// 1 LSB of the exact interpolation of the two end intensities (step rounding <= 2^(k-16) LSB).
TEST(ShadeKernels, NoDriftOnTheLongestSpan) {
    scene sc;
    const span<6> s = make_span(longest_span, na, nb, pa, pb);
    const std::vector<rgb888> ph = run_phong(sc, s, longest_span);
    for (int k = 1; k <= max_segment_k; ++k) {
        const std::vector<rgb888> cb = run_combined(sc, s, k, longest_span);
        const int seg = 1 << k;
        int worst_inside = 0;
        for (int x = 0; x < longest_span; ++x) {
            if (x % seg == 0 || x == longest_span - 1) {
                ASSERT_EQ(cb[std::size_t(x)], ph[std::size_t(x)]) << "k " << k << " end point " << x;
            } else {
                // Exact linear interpolation of the end points (as 8-bit values, so +-1 for rounding).
                const int a = x / seg * seg, b = std::min(a + seg, longest_span - 1);
                const double f = double(x - a) / (b - a);
                const rgb888 A = ph[std::size_t(a)], B = ph[std::size_t(b)];
                const double r = A.r + (B.r - A.r) * f;
                worst_inside = std::max(worst_inside, int(std::ceil(std::fabs(cb[std::size_t(x)].r - r) - 1e-9)));
            }
        }
        EXPECT_LE(worst_inside, 1) << "k " << k;
    }
}

// Spans of one pixel and spans shorter than 2^k: every pixel written, end points exact.
TEST(ShadeKernels, ShortSpans) {
    scene sc;
    for (int k = 0; k <= max_segment_k; ++k)
        for (int n = 1; n <= (1 << k) + 1 && n <= 40; ++n) {
            const span<6> s = make_span(n, na, nb, pa, pb, 3);
            const std::vector<rgb888> cb = run_combined(sc, s, k, 50), ph = run_phong(sc, s, 50);
            const std::vector<rgb888> ex = run_combined<partial_segment::extrapolate>(sc, s, k, 50);
            EXPECT_EQ(cb[0], (rgb888{1, 2, 3}));  // untouched outside the span
            EXPECT_EQ(cb[2], (rgb888{1, 2, 3}));
            EXPECT_EQ(cb[std::size_t(3 + n)], (rgb888{1, 2, 3}));
            EXPECT_EQ(cb[3], ph[3]);
            EXPECT_EQ(cb[std::size_t(3 + n - 1)], ph[std::size_t(3 + n - 1)]) << "k " << k << " n " << n;
            EXPECT_EQ(ex[3], ph[3]);
            for (int x = 3; x < 3 + n; ++x) {  // every pixel written (a highlight inside may be missed)
                EXPECT_NE(cb[std::size_t(x)], (rgb888{1, 2, 3}));
                EXPECT_NE(ex[std::size_t(x)], (rgb888{1, 2, 3}));
            }
        }
}

// k beyond the largest is clamped; the largest k on a long span is still exact at its ends.
TEST(ShadeKernels, LargestK) {
    scene sc;
    row_target t(600);
    combined_shader<row_target, no_depth, F, 4> sh(t, nullptr, sc.lt, sc.spec, 99);
    EXPECT_EQ(sh.k(), max_segment_k);
    sh.set_k(-3);
    EXPECT_EQ(sh.k(), 0);
    const span<6> s = make_span(600, na, nb, pa, pb);
    const std::vector<rgb888> cb = run_combined(sc, s, max_segment_k, 600), ph = run_phong(sc, s, 600);
    EXPECT_EQ(cb[0], ph[0]);
    EXPECT_EQ(cb[256], ph[256]);
    EXPECT_EQ(cb[512], ph[512]);
    EXPECT_EQ(cb[599], ph[599]);
}

// Opposite vertex normals: the interpolated normal passes through zero (exactly, at the middle
// pixel); every pixel is defined and within [ambient, 255], in every kernel.
TEST(ShadeKernels, OppositeNormals) {
    scene sc;
    const int a[3] = {0, 0, 16384}, b[3] = {0, 0, -16384};
    const span<6> s = make_span(201, a, b, pa, pb);
    for (int k = 0; k <= 6; ++k) {
        const std::vector<rgb888> cb = run_combined(sc, s, k, 201);
        for (const rgb888& p : cb) EXPECT_GE(p.r, sc.mat.ambient.r);
    }
    const std::vector<rgb888> ph = run_phong(sc, s, 201);
    EXPECT_GE(ph[100].r, sc.mat.ambient.r);
}

// Depth: no_depth and an all-passing depth buffer give the same pixels; a nearer stored depth
// keeps every pixel untouched; passing pixels store z >> 16.
TEST(ShadeKernels, DepthIsATemplateChoice) {
    scene sc;
    const span<6> s = make_span(100, na, nb, pa, pb);
    row_target t1(100), t2(100), t3(100);
    std::vector<std::uint16_t> far(100, 0xFFFF), near(100, 10);
    depth_buffer d1(far.data(), 100, 1), d2(near.data(), 100, 1);
    combined_shader<row_target, depth_buffer, F, 4> a(t1, &d1, sc.lt, sc.spec, 3);
    combined_shader<row_target, depth_buffer, F, 4> b(t2, &d2, sc.lt, sc.spec, 3);
    a(s);
    b(s);
    EXPECT_EQ(t1.px, run_combined(sc, s, 3, 100));
    EXPECT_EQ(far[50], 1000);
    for (const rgb888& p : t2.px) EXPECT_EQ(p, (rgb888{1, 2, 3}));
    gouraud_shader<row_target, depth_buffer> g(t3, &d2);
    span<3> gs{};
    gs.x1 = 100;
    gs.z = 5u << 16;
    g(gs);  // depth 5 < 10 passes everywhere
    EXPECT_EQ(near[0], 5);
    EXPECT_EQ(t3.px[99], (rgb888{0, 0, 0}));
}

// Gouraud: 8.7 varyings rounded to nearest per pixel, up to full scale and a little above it (the
// plane error the rasterizer can add), never wrapped in that range (gouraud.hpp: no clamp needed).
TEST(ShadeKernels, GouraudRounding) {
    row_target t(256);
    gouraud_shader<row_target> g(t);
    span<3> s{};
    s.x1 = 256;
    s.v[0] = 0;
    s.dv[0] = 128 << 16;         // +1.0 per pixel
    s.v[1] = (32640 << 16) + 5;  // full scale plus a little (plane rounding)
    s.dv[1] = 0;
    s.v[2] = 64 << 16;  // 0.5: rounds up
    s.dv[2] = -(1 << 10);
    g(s);
    for (int x = 0; x < 256; ++x) {
        EXPECT_EQ(t.px[std::size_t(x)].r, std::min(x, 255));
        EXPECT_EQ(t.px[std::size_t(x)].g, 255);
        EXPECT_LE(t.px[std::size_t(x)].b, 1);
    }
}

// Saturated segments (many bright lights) interpolate between saturated ends: no wrap.
TEST(ShadeKernels, SaturatedRamp) {
    light_set<8> ls;
    for (int i = 0; i < 8; ++i) {
        light l;
        l.vector = v16(0.1 * i - 0.4, 0.2, 1);
        (void)ls.add(l);
    }
    material m;
    m.ambient = m.diffuse = m.specular = {255, 255, 255};
    lighting<8> lt;
    ASSERT_EQ(prepare(ls, m, 12, lt), status::ok);
    std::vector<std::uint16_t> st(specular_table::entries_for(10));
    specular_table spec;
    ASSERT_EQ(prepare_specular(spec, st.data(), st.size(), 10, 32), status::ok);
    row_target t(64);
    combined_shader<row_target, no_depth, feature_specular, 8> sh(t, nullptr, lt, spec, 4);
    const span<6> s = make_span(64, na, nb, pa, pb);
    sh(s);
    for (const rgb888& p : t.px) EXPECT_EQ(p, (rgb888{255, 255, 255}));
}
