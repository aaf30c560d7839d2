// Misuse never corrupts memory (shade/draw_checks.hpp): a draw clips to its target
// whatever cfg.raster.clip says, an unset clip is the whole target, and a kernel missing a feature the
// lighting needs, disagreeing position units, a null depth buffer, one that does not cover the target
// or an unbuilt t^n table are statuses. Buffers carry canaries on both sides.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "q3d/meshes/icosphere.hpp"
#include "q3d/scene.hpp"

namespace {

using q3d::shading;
constexpr std::uint16_t canary = 0xA5C3;
constexpr std::size_t guard = 64;

// A buffer of n entries with `guard` canaries on each side.
struct guarded {
    std::vector<std::uint16_t> raw;
    explicit guarded(std::size_t n) : raw(n + 2 * guard, canary) {
        for (std::size_t i = 0; i < n; ++i) raw[guard + i] = 0;
    }
    std::uint16_t* data() { return raw.data() + guard; }
    bool intact() const {
        for (std::size_t i = 0; i < guard; ++i)
            if (raw[i] != canary || raw[raw.size() - 1 - i] != canary) return false;
        return true;
    }
};

struct fixture {
    std::int16_t pos[3 * 162], nrm[3 * 162];
    std::uint16_t idx[3 * 320];
    q3d::scene<2> sc;
    fixture() {
        EXPECT_EQ(q3d::meshes::make_icosphere(4, pos, nrm, idx, 162, 320, sc.model), q3d::status::ok);
        sc.fill = q3d::q16_16::from_int(1);
        q3d::shade::light pt{};
        pt.kind = q3d::shade::light_kind::point;
        pt.vector = {q3d::q16_16::from_int(1), q3d::q16_16::from_int(0), q3d::q16_16::from_int(-2)};
        sc.lights.add(pt);
        EXPECT_EQ(q3d::prepare(sc, 240, 240), q3d::status::ok);
    }
};

std::vector<std::uint16_t> full_rows(fixture& f, int y0, int rows) {
    std::vector<q3d::rgb565> px(240 * 240, q3d::rgb565{0});
    std::vector<std::uint16_t> z(px.size(), 0xFFFF);
    q3d::framebuffer<q3d::rgb565> fb(px.data(), 240, 240);
    q3d::depth_buffer db(z.data(), 240, 240);
    EXPECT_EQ(q3d::draw(f.sc, fb, &db), q3d::status::ok);
    std::vector<std::uint16_t> out;
    for (int i = y0 * 240; i < (y0 + rows) * 240; ++i) out.push_back(px[std::size_t(i)].v);
    return out;
}

// A band framebuffer (240x8) drawn with the frame's clip (0,0,240,240) must not write out of bounds.
TEST(DrawSafety, BandDrawnWithTheFrameClipStaysInTheBand) {
    fixture f;
    f.sc.cfg.raster.clip = q3d::rect{0, 0, 240, 240};
    for (const shading mode : {shading::flat, shading::gouraud, shading::phong, shading::combined, shading::adaptive}) {
        f.sc.mode = mode;
        for (const int y0 : {0, 112, 232}) {
            guarded color(240 * 8), depth(240 * 8);
            q3d::framebuffer<q3d::rgb565> band(reinterpret_cast<q3d::rgb565*>(color.data()), 240, 8, 240, y0);
            q3d::depth_buffer z(depth.data(), 240, 8, 240, y0);
            z.clear();
            ASSERT_EQ(q3d::draw(f.sc, band, &z), q3d::status::ok);
            EXPECT_TRUE(color.intact()) << "mode " << int(mode) << " band at " << y0;
            EXPECT_TRUE(depth.intact()) << "mode " << int(mode) << " band at " << y0;
            const std::vector<std::uint16_t> want = full_rows(f, y0, 8);
            EXPECT_EQ(std::vector<std::uint16_t>(color.data(), color.data() + 240 * 8), want) << int(mode) << " " << y0;
        }
    }
}

// A depth buffer narrower than the target is refused (buffer_too_small), nothing written.
TEST(DrawSafety, DepthBufferNarrowerThanTheTargetIsRefused) {
    fixture f;
    guarded color(240 * 240), depth(100 * 240);
    q3d::framebuffer<q3d::rgb565> fb(reinterpret_cast<q3d::rgb565*>(color.data()), 240, 240);
    q3d::depth_buffer z(depth.data(), 100, 240);
    z.clear();
    ASSERT_EQ(q3d::draw(f.sc, fb, &z), q3d::status::buffer_too_small);
    EXPECT_TRUE(color.intact());
    EXPECT_TRUE(depth.intact());
    for (int i = 0; i < 240 * 240; ++i) ASSERT_EQ(color.data()[i], 0) << i;
}

TEST(DrawSafety, UnsetClipIsTheWholeTarget) {
    fixture f;
    ASSERT_EQ(f.sc.cfg.raster.clip, q3d::rect{});
    const std::vector<std::uint16_t> unset = full_rows(f, 0, 240);
    f.sc.cfg.raster.clip = q3d::rect{0, 0, 240, 240};
    EXPECT_EQ(full_rows(f, 0, 240), unset);
    int lit = 0;
    for (std::uint16_t p : unset) lit += p != 0;
    EXPECT_GT(lit, 240 * 240 / 3);
    // A clip that is set but misses the target draws nothing.
    f.sc.cfg.raster.clip = q3d::rect{300, 300, 400, 400};
    for (std::uint16_t p : full_rows(f, 0, 240)) ASSERT_EQ(p, 0);
}

TEST(DrawSafety, WrongInputsAreStatuses) {
    fixture f;
    std::vector<q3d::rgb565> px(240 * 240);
    std::vector<std::uint16_t> zs(px.size(), 0xFFFF);
    q3d::framebuffer<q3d::rgb565> fb(px.data(), 240, 240);
    q3d::depth_buffer z(zs.data(), 240, 240);
    namespace sh = q3d::shade;
    const auto& s = f.sc;
    // The lighting needs specular and point lights: a kernel without them is refused.
    EXPECT_EQ(sh::draw_phong<0>(s.model, s.st, s.cfg, s.lt, s.spec, fb, &z), q3d::status::unsupported);
    EXPECT_EQ(sh::draw_gouraud<sh::feature_specular>(s.model, s.st, s.cfg, s.lt, s.spec, fb, &z),
              q3d::status::unsupported);
    constexpr unsigned F = sh::feature_specular | sh::feature_point_lights;
    EXPECT_EQ(sh::draw_phong<F>(s.model, s.st, s.cfg, s.lt, s.spec, fb, &z), q3d::status::ok);
    // Position units that disagree.
    sh::shade_transform st = s.st;
    st.position_frac_bits = 10;
    EXPECT_EQ(sh::draw_phong<F>(s.model, st, s.cfg, s.lt, s.spec, fb, &z), q3d::status::bad_argument);
    // A null depth buffer where the kernel tests depth; an invalid target.
    EXPECT_EQ(sh::draw_phong<F>(s.model, s.st, s.cfg, s.lt, s.spec, fb, static_cast<q3d::depth_buffer*>(nullptr)),
              q3d::status::bad_argument);
    q3d::framebuffer<q3d::rgb565> none(nullptr, 240, 240);
    EXPECT_EQ(sh::draw_phong<F>(s.model, s.st, s.cfg, s.lt, s.spec, none, &z), q3d::status::bad_argument);
    // A t^n table never built.
    const sh::specular_table unbuilt{};
    EXPECT_EQ(sh::draw_combined<F>(s.model, s.st, s.cfg, s.lt, unbuilt, fb, &z, 3), q3d::status::bad_argument);
    // Light counts beyond the lighting's arrays.
    sh::lighting<2> lt = s.lt;
    lt.dir_count = 3;
    EXPECT_EQ(sh::draw_phong<F>(s.model, s.st, s.cfg, lt, s.spec, fb, &z), q3d::status::bad_argument);
}

} // namespace
