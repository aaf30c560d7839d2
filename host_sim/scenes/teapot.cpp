// host_sim/scenes/teapot.cpp - tessellate Newell's 32 bicubic Bezier patches into triangles.
//
// Each patch is sampled on a regular (u, v) grid. Shared patch edges evaluate to bit-identical points
// (the Bernstein weights at u = 0 or 1 are exactly 0 and 1), so fit_mesh welds them and the normals come
// out smooth across patches. The lid's top and the bottom's centre are degenerate patches (one row of
// control points collapses to a point): their zero-area triangles are dropped by fit_mesh and the apex
// gets the average normal of the triangles around it.
//
// Orientation: the published patches do not all face the same way, so each patch's winding is checked
// at its centre against a reference point inside the part: the teapot's axis for the round parts, the
// middle of the tube for the handle and the spout (the average of the two half-tube patches' centres).
#include <cmath>

#include "scenes/scene_builders.hpp"
#include "scenes/surface.hpp"
#include "scenes/teapot_data.hpp"

namespace q3d::sim {

namespace {

raw_vec3 control(int patch, int row, int col) {
    const double* c = teapot::control_points[teapot::patches[patch][row * 4 + col]];
    return {c[0], c[2], -c[1]};  // z up to y up, keeping the handedness
}

void bernstein(double t, double b[4]) {
    const double s = 1 - t;
    b[0] = s * s * s;
    b[1] = 3 * t * s * s;
    b[2] = 3 * t * t * s;
    b[3] = t * t * t;
}

void bernstein_derivative(double t, double d[4]) {
    const double s = 1 - t;
    d[0] = -3 * s * s;
    d[1] = 3 * s * s - 6 * t * s;
    d[2] = 6 * t * s - 3 * t * t;
    d[3] = 3 * t * t;
}

// Sum over rows then columns in a fixed order, so shared edges give identical doubles.
raw_vec3 evaluate(int patch, const double bu[4], const double bv[4]) {
    raw_vec3 p;
    for (int r = 0; r < 4; ++r) {
        raw_vec3 row;
        for (int c = 0; c < 4; ++c) {
            const raw_vec3 q = control(patch, r, c);
            row = {row.x + bu[c] * q.x, row.y + bu[c] * q.y, row.z + bu[c] * q.z};
        }
        p = {p.x + bv[r] * row.x, p.y + bv[r] * row.y, p.z + bv[r] * row.z};
    }
    return p;
}

raw_vec3 point_at(int patch, double u, double v) {
    double bu[4], bv[4];
    bernstein(u, bu);
    bernstein(v, bv);
    return evaluate(patch, bu, bv);
}

raw_vec3 cross(raw_vec3 a, raw_vec3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }

// The patch's own normal direction (du x dv) at its centre.
raw_vec3 centre_normal(int patch) {
    double bu[4], bv[4], du[4], dv[4];
    bernstein(0.5, bu);
    bernstein(0.5, bv);
    bernstein_derivative(0.5, du);
    bernstein_derivative(0.5, dv);
    return cross(evaluate(patch, du, bv), evaluate(patch, bu, dv));
}

// The point inside the part that patch belongs to (see the file comment).
raw_vec3 inside_point(int patch) {
    if (patch >= 12 && patch < 20) {  // handle 12..15, spout 16..19: pairs of half tubes
        const int first = patch - (patch % 2);
        const raw_vec3 a = point_at(first, 0.5, 0.5), b = point_at(first + 1, 0.5, 0.5);
        return {(a.x + b.x) / 2, (a.y + b.y) / 2, (a.z + b.z) / 2};
    }
    const raw_vec3 c = point_at(patch, 0.5, 0.5);
    return {0, c.y, 0};  // on the vertical axis, at the patch's height
}

} // namespace

raw_mesh build_teapot(int segments) {
    raw_mesh m;
    for (int patch = 0; patch < 32; ++patch) {
        const raw_vec3 c = point_at(patch, 0.5, 0.5), in = inside_point(patch);
        const raw_vec3 n = centre_normal(patch);
        const raw_vec3 away = {c.x - in.x, c.y - in.y, c.z - in.z};
        const bool flip = n.x * away.x + n.y * away.y + n.z * away.z < 0;
        // The grid is oriented by du x dv (or its opposite), which add_grid turns into the winding.
        add_grid(m, segments, segments, [patch, flip](double u, double v) {
            double bu[4], bv[4];
            bernstein(u, bu);
            bernstein(v, bv);
            // At the degenerate rows du vanishes; step inward a little for the orientation only.
            const double ue = std::fmin(std::fmax(u, 1e-3), 1 - 1e-3), ve = std::fmin(std::fmax(v, 1e-3), 1 - 1e-3);
            double bue[4], bve[4], due[4], dve[4];
            bernstein(ue, bue);
            bernstein(ve, bve);
            bernstein_derivative(ue, due);
            bernstein_derivative(ve, dve);
            raw_vec3 o = cross(evaluate(patch, due, bve), evaluate(patch, bue, dve));
            if (flip) o = {-o.x, -o.y, -o.z};
            return surface_point{evaluate(patch, bu, bv), o};
        }, false);
    }
    return m;
}

} // namespace q3d::sim
