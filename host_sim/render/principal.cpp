// host_sim/render/principal.cpp - see principal.hpp.
#include "render/principal.hpp"

#include <cmath>
#include <utility>

namespace q3d::sim {

namespace {

// Eigenvalues (diagonal of `a` on return) and eigenvectors (columns of `v`) of a symmetric 3x3 matrix
// by cyclic Jacobi rotations.
void jacobi(double a[3][3], double v[3][3]) {
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) v[i][j] = i == j;
    for (int sweep = 0; sweep < 50; ++sweep) {
        const double off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
        if (off < 1e-30 * (a[0][0] * a[0][0] + a[1][1] * a[1][1] + a[2][2] * a[2][2]) || off == 0) return;
        for (int p = 0; p < 2; ++p)
            for (int q = p + 1; q < 3; ++q) {
                if (a[p][q] == 0) continue;
                const double theta = (a[q][q] - a[p][p]) / (2 * a[p][q]);
                const double t = (theta >= 0 ? 1 : -1) / (std::fabs(theta) + std::sqrt(theta * theta + 1));
                const double c = 1 / std::sqrt(t * t + 1), s = t * c;
                for (int k = 0; k < 3; ++k) {  // a = J^T a J
                    const double akp = a[k][p], akq = a[k][q];
                    a[k][p] = c * akp - s * akq;
                    a[k][q] = s * akp + c * akq;
                }
                for (int k = 0; k < 3; ++k) {
                    const double apk = a[p][k], aqk = a[q][k];
                    a[p][k] = c * apk - s * aqk;
                    a[q][k] = s * apk + c * aqk;
                }
                for (int k = 0; k < 3; ++k) {
                    const double vkp = v[k][p], vkq = v[k][q];
                    v[k][p] = c * vkp - s * vkq;
                    v[k][q] = s * vkp + c * vkq;
                }
            }
    }
}

q16_16 qd(double v) { return q16_16::from_raw(static_cast<std::int32_t>(std::lround(v * 65536.0))); }

} // namespace

principal_axes principal_axes_of(const q3d::mesh& m) {
    principal_axes r;
    if (m.vertex_count == 0) return r;
    double mean[3] = {0, 0, 0};
    for (std::uint32_t i = 0; i < m.vertex_count; ++i)
        for (int k = 0; k < 3; ++k) mean[k] += m.positions[i * 3 + std::uint32_t(k)];
    for (double& x : mean) x /= m.vertex_count;
    double cov[3][3] = {};
    for (std::uint32_t i = 0; i < m.vertex_count; ++i) {
        double d[3];
        for (int k = 0; k < 3; ++k) d[k] = m.positions[i * 3 + std::uint32_t(k)] - mean[k];
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b) cov[a][b] += d[a] * d[b] / m.vertex_count;
    }
    double v[3][3];
    jacobi(cov, v);
    int order[3] = {0, 1, 2};  // largest eigenvalue first
    for (int i = 0; i < 3; ++i)
        for (int j = i + 1; j < 3; ++j)
            if (cov[order[j]][order[j]] > cov[order[i]][order[i]]) std::swap(order[i], order[j]);
    for (int i = 0; i < 3; ++i) {
        r.extent[i] = std::sqrt(std::fmax(cov[order[i]][order[i]], 0.0));
        for (int k = 0; k < 3; ++k) r.axis[i][k] = v[k][order[i]];
    }
    return r;
}

bool is_thin(const principal_axes& a) { return a.extent[0] > 0 && a.extent[2] < thin_ratio * a.extent[0]; }

mat4 face_on_turn(const q3d::mesh& m) {
    const principal_axes p = principal_axes_of(m);
    if (!is_thin(p)) return identity4();
    // Rodrigues: the rotation about n x z by the angle between n and z (n signed so that n.z >= 0).
    double n[3] = {p.axis[2][0], p.axis[2][1], p.axis[2][2]};
    if (n[2] < 0)
        for (double& x : n) x = -x;
    const double w[3] = {n[1], -n[0], 0};  // n x (0, 0, 1)
    const double c = n[2];
    const double k = 1 / (1 + c);
    const double r[3][3] = {{1 - k * w[1] * w[1], k * w[0] * w[1], w[1]},
                            {k * w[0] * w[1], 1 - k * w[0] * w[0], -w[0]},
                            {-w[1], w[0], c}};
    mat4 t = identity4();
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) t.m[i][j] = qd(r[i][j]);
    return t;
}

} // namespace q3d::sim
