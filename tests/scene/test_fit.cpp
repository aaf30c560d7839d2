// Framing a mesh (q3d/geometry/fit.hpp): the bounding sphere, the fit matrix, the camera distance,
// and the image that does not depend on the mesh's units.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <vector>

#include "q3d/geometry/fit.hpp"
#include "q3d/geometry/transform.hpp"
#include "q3d/meshes/cube.hpp"
#include "q3d/meshes/icosphere.hpp"
#include "q3d_seed.hpp"
#include "render_support.hpp"

namespace {

using q3d::q16_16;

TEST(Fit, CubeSphereIsCentredAndEnclosing) {
    q3d::bounding_sphere b{};
    ASSERT_EQ(q3d::mesh_bounding_sphere(q3d::meshes::cube(), b), q3d::status::ok);
    EXPECT_EQ(b.center[0], 0);
    EXPECT_EQ(b.center[1], 0);
    EXPECT_EQ(b.center[2], 0);
    EXPECT_EQ(b.radius, 56756u);  // ceil(2 * 16384 * sqrt(3)) half steps
    q3d::mat4 fit{};
    ASSERT_EQ(q3d::fit_matrix(b, fit), q3d::status::ok);
    EXPECT_EQ(fit.m[0][0].raw(), 37837);  // round(2^31 / 56756): 1 / sqrt(3)
}

TEST(Fit, RejectsWhatHasNoSize) {
    q3d::bounding_sphere b{};
    EXPECT_EQ(q3d::mesh_bounding_sphere(q3d::mesh{}, b), q3d::status::bad_argument);
    const std::int16_t one_point[6] = {100, -7, 3, 100, -7, 3};
    q3d::mesh m{};
    m.positions = one_point;
    m.vertex_count = 2;
    ASSERT_EQ(q3d::mesh_bounding_sphere(m, b), q3d::status::ok);
    q3d::mat4 fit{};
    EXPECT_EQ(q3d::fit_matrix(b, fit), q3d::status::bad_argument);
    // A 1-step mesh in the corner of q2_14: its offset of 2^15 radii does not fit q16_16.
    const std::int16_t corner[6] = {32767, 32767, 32767, 32766, 32767, 32767};
    m.positions = corner;
    ASSERT_EQ(q3d::mesh_bounding_sphere(m, b), q3d::status::ok);
    EXPECT_EQ(q3d::fit_matrix(b, fit), q3d::status::bad_argument);
    q3d::framing f{};
    q3d::bounding_sphere unit{};
    unit.radius = 32768;
    EXPECT_EQ(q3d::frame_mesh(unit, 0, q16_16::one(), q16_16::one(), f), q3d::status::bad_argument);
    EXPECT_EQ(q3d::frame_mesh(unit, 10923, q16_16{}, q16_16::one(), f), q3d::status::bad_argument);
    EXPECT_EQ(q3d::frame_mesh(unit, 10923, q16_16::one(), q16_16{}, f), q3d::status::bad_argument);
    EXPECT_EQ(q3d::frame_mesh(unit, 10923, q16_16::one(), q16_16::from_int(2), f), q3d::status::bad_argument);
    EXPECT_EQ(q3d::frame_mesh(unit, 10923, q16_16::one(), q16_16::one(), f), q3d::status::ok);
}

// Random point clouds: every fitted vertex inside the unit sphere (within the fit's rounding) and the
// farthest on it. Seeded; the worst deviation is printed.
TEST(Fit, FittedVerticesFillTheUnitSphere) {
    std::mt19937 rng(q3d_test::seed("Fit.FittedVerticesFillTheUnitSphere"));
    double worst_out = 0, worst_gap = 0;
    for (int trial = 0; trial < 2000; ++trial) {
        const int extent = 2 + static_cast<int>(rng() % 32766), n = 1 + static_cast<int>(rng() % 50);
        const int lo = -32768, span = 65536 - extent;
        const int base[3] = {lo + static_cast<int>(rng() % span), lo + static_cast<int>(rng() % span),
                             lo + static_cast<int>(rng() % span)};
        std::vector<std::int16_t> p(3 * std::size_t(n) + 6);
        for (int c = 0; c < 3; ++c) {  // two points pin the extent on axis 0
            p[c] = static_cast<std::int16_t>(base[c]);
            p[3 + c] = static_cast<std::int16_t>(base[c] + (c == 0 ? extent : 0));
        }
        for (std::size_t i = 6; i < p.size(); ++i) p[i] = static_cast<std::int16_t>(base[i % 3] + rng() % extent);
        q3d::mesh m{};
        m.positions = p.data();
        m.vertex_count = static_cast<std::uint32_t>(p.size() / 3);
        q3d::bounding_sphere b{};
        q3d::mat4 fit{};
        ASSERT_EQ(q3d::mesh_bounding_sphere(m, b), q3d::status::ok);
        if (q3d::fit_matrix(b, fit) != q3d::status::ok) continue;  // tiny and far off: tested above
        double r_max = 0;
        for (std::uint32_t i = 0; i < m.vertex_count; ++i) {
            const q3d::vec4_16 v = q3d::transform_vertex(fit, m, i);
            const double x = v.x.raw() / 65536.0, y = v.y.raw() / 65536.0, z = v.z.raw() / 65536.0;
            r_max = std::fmax(r_max, std::sqrt(x * x + y * y + z * z));
        }
        // The fit's rounding, 2^-17 (1 + |p|) per coordinate, plus transform_point's 2^-17: 4 * 2^-17 * sqrt(3).
        const double slack = 4 * 1.7321 / 131072;
        worst_out = std::fmax(worst_out, r_max - 1);
        worst_gap = std::fmax(worst_gap, 1 - r_max);
        ASSERT_LE(r_max, 1 + slack) << "trial " << trial;
        ASSERT_GE(r_max, 1 - slack - 2.0 / extent) << "trial " << trial;  // radius rounded up a half step
    }
    std::printf("fitted radius: worst %.3g outside, %.3g inside the unit sphere\n", worst_out, worst_gap);
}

// framing_distance against double: d = sqrt(1 + (cot(fov / 2) / fill)^2), cot over the narrower side.
TEST(Fit, DistanceMatchesDouble) {
    const double pi = 3.14159265358979323846;
    double worst = 0;
    const int aspects[][2] = {{1, 1}, {4, 3}, {3, 4}, {16, 9}, {1, 3}};
    const int fills[][2] = {{1, 1}, {9, 10}, {1, 2}, {1, 10}};
    for (int fov = 200; fov <= 32000; fov += 97)
        for (const auto& a : aspects)
            for (const auto& fl : fills) {
                q16_16 d{};
                const q16_16 aspect = q16_16::ratio(a[0], a[1]), fill = q16_16::ratio(fl[0], fl[1]);
                if (q3d::framing_distance(static_cast<std::uint16_t>(fov), aspect, fill, d) != q3d::status::ok) {
                    continue;  // beyond q16_16 at the narrowest fields of view
                }
                double g = 1 / std::tan(fov * pi / 65536);
                if (aspect.raw() < 65536) g /= aspect.raw() / 65536.0;
                g /= fill.raw() / 65536.0;
                // The focal length's rounding (0.5 LSB + f 2^-27) grows by 1 / (aspect fill); g's and d's
                // own roundings add 0.5 LSB each.
                const double a_f = std::fmin(aspect.raw() / 65536.0, 1) * (fill.raw() / 65536.0);
                const double bound = 1.0 + (0.5 + g * a_f * 65536 / 134217728.0) / a_f;
                const double want = std::sqrt(1 + g * g) * 65536, err = std::fabs(d.raw() - want);
                worst = std::fmax(worst, err / bound);
                ASSERT_LE(err, bound) << "fov " << fov << " aspect " << a[0] << "/" << a[1];
            }
    std::printf("distance: worst error %.3f of the bound (1 + (0.5 + f 2^-27) / (aspect fill) LSB)\n", worst);
}

// The silhouette of the framed unit sphere spans `fill` of the frame's height.
TEST(Fit, SphereSpansTheFill) {
    static std::int16_t pos[3 * 642], nrm[3 * 642];
    static std::uint16_t idx[3 * 1280];
    q3d::mesh m{};
    ASSERT_EQ(q3d::meshes::make_icosphere(8, pos, nrm, idx, 642, 1280, m), q3d::status::ok);
    for (const int den : {1, 2, 4}) {
        q3d_test::frame img;
        ASSERT_EQ(q3d_test::render_framed(m, 320, 240, q16_16::ratio(1, den), 0, 0, img), q3d::status::ok);
        int top = img.h, bottom = -1;
        for (int y = 0; y < img.h; ++y)
            for (int x = 0; x < img.w; ++x)
                if (img.px[std::size_t(y) * img.w + x].v != 0) {
                    top = std::min(top, y);
                    bottom = std::max(bottom, y);
                }
        const double want = 240.0 / den, got = bottom - top + 1;
        EXPECT_NEAR(got, want, 2.0 + want * 0.01) << "fill 1/" << den;  // a polyhedron's silhouette
    }
}

// What a mesh tool does with a file in any unit: centre on the box, scale so the largest half-extent is
// raw 16384, keep the size in `scale` (saturated to q16_16). Double, as host_sim/mesh_io/fit.cpp.
struct tool_mesh {
    std::vector<std::int16_t> pos;
    q3d::mesh m;
};

void tool_fit(const std::vector<double>& obj, const std::uint16_t* idx, std::uint32_t tris, tool_mesh& out) {
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    for (std::size_t i = 0; i < obj.size(); ++i) {
        lo[i % 3] = std::fmin(lo[i % 3], obj[i]);
        hi[i % 3] = std::fmax(hi[i % 3], obj[i]);
    }
    double half = 0;
    for (int c = 0; c < 3; ++c) half = std::fmax(half, (hi[c] - lo[c]) / 2);
    out.pos.resize(obj.size());
    for (std::size_t i = 0; i < obj.size(); ++i)
        out.pos[i] = static_cast<std::int16_t>(std::lround((obj[i] - (lo[i % 3] + hi[i % 3]) / 2) / half * 16384));
    out.m = q3d::mesh{};
    out.m.positions = out.pos.data();
    out.m.indices = idx;
    out.m.vertex_count = static_cast<std::uint32_t>(obj.size() / 3);
    out.m.triangle_count = tris;
    const double s = std::round(half * 65536);
    out.m.scale = q16_16::from_raw(s > 2147483647.0 ? 2147483647 : (s < 1 ? 1 : static_cast<std::int32_t>(s)));
}

// The same mesh in units from 1e-6 to 1e6 gives the same image, pixel for pixel.
TEST(Fit, SameImageAtEveryUnit) {
    static std::int16_t pos[3 * 162];
    static std::uint16_t idx[3 * 320];
    q3d::mesh ico{};
    ASSERT_EQ(q3d::meshes::make_icosphere(4, pos, nullptr, idx, 162, 320, ico), q3d::status::ok);
    // An off-centre, stretched shape so that centring and the largest extent matter.
    std::vector<double> unit(3 * 162);
    for (int i = 0; i < 3 * 162; ++i) unit[i] = pos[i] / 16384.0 * (i % 3 == 0 ? 1.7 : 1.0) + (i % 3 == 1 ? 0.3 : 0);
    q3d_test::frame ref;
    bool have_ref = false;
    for (int e = -6; e <= 6; ++e)
        for (const double mant : {1.0, 3.7}) {
            const double scale = mant * std::pow(10.0, e);
            std::vector<double> obj(unit.size());
            for (std::size_t i = 0; i < obj.size(); ++i) obj[i] = unit[i] * scale + 5 * scale;
            tool_mesh tm;
            tool_fit(obj, idx, 320, tm);
            q3d_test::frame img;
            ASSERT_EQ(q3d_test::render_framed(tm.m, 240, 240, q16_16::ratio(9, 10), 5000, 3000, img), q3d::status::ok);
            if (!have_ref) {
                ref = img;
                have_ref = true;
                EXPECT_GT(ref.covered(), 240 * 240 / 4);
                continue;
            }
            EXPECT_EQ(img.hash(), ref.hash()) << "scale " << scale;
        }
}

// A mesh whose raw positions use only part of q2_14 (a hand-made table, a tool that does not fit):
// framing makes it fill the view all the same. Measured: pixels that differ from the full-range mesh.
TEST(Fit, PartialRangeMeshFillsTheView) {
    static std::int16_t pos[3 * 162], small[3 * 162];
    static std::uint16_t idx[3 * 320];
    q3d::mesh ico{};
    ASSERT_EQ(q3d::meshes::make_icosphere(4, pos, nullptr, idx, 162, 320, ico), q3d::status::ok);
    q3d_test::frame ref;
    ASSERT_EQ(q3d_test::render_framed(ico, 240, 240, q16_16::one(), 1000, 2000, ref), q3d::status::ok);
    for (const int div : {2, 16, 128}) {
        for (int i = 0; i < 3 * 162; ++i) small[i] = static_cast<std::int16_t>(pos[i] / div - 9000);
        q3d::mesh m = ico;
        m.positions = small;
        q3d_test::frame img;
        ASSERT_EQ(q3d_test::render_framed(m, 240, 240, q16_16::one(), 1000, 2000, img), q3d::status::ok);
        int diff = 0;
        for (std::size_t i = 0; i < img.px.size(); ++i) diff += (img.px[i].v != 0) != (ref.px[i].v != 0);
        std::printf("raw range 1/%d: %d of %d covered pixels differ in coverage\n", div, diff, ref.covered());
        EXPECT_LE(diff, ref.covered() / 50 + 8 * div) << "1/" << div;
    }
}

} // namespace
