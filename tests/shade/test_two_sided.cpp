// tests/shade/test_two_sided.cpp - the two-sided lighting feature bit (q3d/shade/light.hpp,
// feature_two_sided): a normal facing away from the viewer is lit as its negation; without the bit
// nothing changes; prepare() sets the bit from the light set. Exhaustive over a grid of unit normals.
#include <gtest/gtest.h>

#include <cmath>

#include "shade_test_util.hpp"

using namespace q3d;
using namespace q3d::shade;
using shade_test::n14;
using shade_test::v16;

namespace {

struct two_sided_rig {
    light_set<4> ls;
    material mat;
    lighting<4> lt;
    std::vector<std::uint16_t> storage;
    specular_table spec;
    explicit two_sided_rig(bool two_sided, bool local)
        : storage(specular_table::entries_for(recommended_specular_bits(32))) {
        light d;
        d.vector = v16(-1, 1, 1);
        (void)ls.add(d);
        light p;
        p.kind = light_kind::point;
        p.vector = v16(1, 1, 2);
        (void)ls.add(p);
        ls.two_sided = two_sided;
        ls.viewer = local ? viewer_kind::local : viewer_kind::infinite;
        EXPECT_EQ(prepare(ls, mat, 12, lt), status::ok);
        EXPECT_EQ(prepare_specular(spec, storage.data(), storage.size(), recommended_specular_bits(32), 32),
                  status::ok);
    }
};

bool same(const rgb_intensity& a, const rgb_intensity& b) { return a.r == b.r && a.g == b.g && a.b == b.b; }

vec3_n negated(vec3_n n) { return n14(-n.x.raw(), -n.y.raw(), -n.z.raw()); }

// Unit normals on a grid of directions, rounded to q2_14.
template <class Fn>
void for_each_normal(Fn&& fn) {
    for (int a = 0; a < 36; ++a)
        for (int b = -8; b <= 8; ++b) {
            const double th = a * 3.14159265358979 / 18, ph = b * 3.14159265358979 / 17;
            fn(n14(int(std::lround(std::cos(ph) * std::cos(th) * 16384)), int(std::lround(std::cos(ph) * std::sin(th) * 16384)),
                   int(std::lround(std::sin(ph) * 16384))));
        }
}

TEST(ShadeTwoSided, PrepareSetsTheBitOnlyWhenAsked) {
    EXPECT_EQ(two_sided_rig(false, false).lt.features & feature_two_sided, 0u);
    EXPECT_NE(two_sided_rig(true, false).lt.features & feature_two_sided, 0u);
    EXPECT_EQ(all_features & feature_two_sided, 0u);  // the lighting-model bits; kernel_features adds it
}

TEST(ShadeTwoSided, BackFacingNormalsAreLitAsTheirNegation) {
    for (bool local : {false, true}) {
        const two_sided_rig r(true, local);
        constexpr unsigned F = feature_specular | feature_point_lights | feature_two_sided;
        constexpr unsigned FL = F | feature_local_viewer;
        const std::int32_t p[3] = {1 << 18, -(1 << 17), -(3 << 20)};  // in front of the eye
        int flipped = 0;
        for_each_normal([&](vec3_n n) {
            const rgb_intensity two = local ? light_at<FL>(r.lt, r.spec, n, p) : light_at<F>(r.lt, r.spec, n, p);
            const rgb_intensity one = local ? light_at<FL & ~feature_two_sided>(r.lt, r.spec, n, p)
                                            : light_at<F & ~feature_two_sided>(r.lt, r.spec, n, p);
            const rgb_intensity neg = local ? light_at<FL & ~feature_two_sided>(r.lt, r.spec, negated(n), p)
                                            : light_at<F & ~feature_two_sided>(r.lt, r.spec, negated(n), p);
            // V = +z at infinity; towards the eye at -p for a local viewer.
            const double v[3] = {local ? -double(p[0]) : 0.0, local ? -double(p[1]) : 0.0, local ? -double(p[2]) : 1.0};
            const double ndv = n.x.raw() * v[0] + n.y.raw() * v[1] + n.z.raw() * v[2];
            const double vlen = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
            if (std::fabs(ndv) < 16384 * vlen * 2e-3) return;  // on the silhouette: V's rounding decides
            if (ndv < 0) {
                ++flipped;
                EXPECT_TRUE(same(two, neg)) << n.x.raw() << " " << n.y.raw() << " " << n.z.raw();
            } else {
                EXPECT_TRUE(same(two, one)) << n.x.raw() << " " << n.y.raw() << " " << n.z.raw();
            }
        });
        EXPECT_GT(flipped, 100);
    }
}

} // namespace
