// host_sim/mesh_io/assimp_read.cpp - see assimp_read.hpp.
#include "mesh_io/assimp_read.hpp"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cmath>
#include <exception>
#include <utility>

#include "mesh_io/isolated.hpp"
#include "mesh_io/weld.hpp"

namespace q3d::sim {

namespace {

struct mat34 {
    double m[3][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}};
};

mat34 from_ai(const aiMatrix4x4& a) {
    mat34 r;
    const ai_real* row[3] = {a[0], a[1], a[2]};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 4; ++j) r.m[i][j] = double(row[i][j]);
    return r;
}

mat34 operator*(const mat34& a, const mat34& b) {
    mat34 r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 4; ++j)
            r.m[i][j] = a.m[i][0] * b.m[0][j] + a.m[i][1] * b.m[1][j] + a.m[i][2] * b.m[2][j] + (j == 3 ? a.m[i][3] : 0);
    return r;
}

raw_vec3 apply_point(const mat34& t, const aiVector3D& v) {
    const double x = v.x, y = v.y, z = v.z;
    return {t.m[0][0] * x + t.m[0][1] * y + t.m[0][2] * z + t.m[0][3],
            t.m[1][0] * x + t.m[1][1] * y + t.m[1][2] * z + t.m[1][3],
            t.m[2][0] * x + t.m[2][1] * y + t.m[2][2] * z + t.m[2][3]};
}

double determinant(const mat34& t) {
    const auto& m = t.m;
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

// Normals go through the cofactor matrix (the inverse transpose times the determinant): the length does
// not matter, fit_mesh normalises, and the sign follows the determinant (flipped back by the caller).
raw_vec3 apply_normal(const mat34& t, const aiVector3D& v) {
    const auto& m = t.m;
    const double c[3][3] = {{m[1][1] * m[2][2] - m[1][2] * m[2][1], m[1][2] * m[2][0] - m[1][0] * m[2][2],
                             m[1][0] * m[2][1] - m[1][1] * m[2][0]},
                            {m[0][2] * m[2][1] - m[0][1] * m[2][2], m[0][0] * m[2][2] - m[0][2] * m[2][0],
                             m[0][1] * m[2][0] - m[0][0] * m[2][1]},
                            {m[0][1] * m[1][2] - m[0][2] * m[1][1], m[0][2] * m[1][0] - m[0][0] * m[1][2],
                             m[0][0] * m[1][1] - m[0][1] * m[1][0]}};
    const double x = v.x, y = v.y, z = v.z;
    return {c[0][0] * x + c[0][1] * y + c[0][2] * z, c[1][0] * x + c[1][1] * y + c[1][2] * z,
            c[2][0] * x + c[2][1] * y + c[2][2] * z};
}

bool finite(const raw_vec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

// One mesh instance, placed by `t`, appended to `out`.
class scene_joiner {
public:
    scene_joiner(raw_mesh& out, const std::string& name) : out_(out), name_(name), weld_(out.positions) {}

    bool add(const aiMesh& m, const mat34& t, std::string& err) {
        const bool mirrored = determinant(t) < 0;
        const double flip = mirrored ? -1.0 : 1.0;
        if (!m.HasNormals()) all_normals_ = false;
        if (!m.HasVertexColors(0)) all_colours_ = false;
        if (out_.positions.size() + m.mNumVertices > max_raw_vertices ||
            out_.triangles.size() / 3 + m.mNumFaces > max_raw_triangles) {
            err = located(name_, 0, "more than " + std::to_string(max_raw_vertices) + " vertices or triangles");
            return false;
        }
        std::vector<std::uint32_t> position_of(m.mNumVertices);
        const std::size_t normal_base = out_.normals.size();
        for (unsigned i = 0; i < m.mNumVertices; ++i) {
            const raw_vec3 p = apply_point(t, m.mVertices[i]);
            if (!finite(p)) {
                err = located(name_, 0, "a vertex coordinate is not a finite number");
                return false;
            }
            const std::size_t before = out_.positions.size();
            position_of[i] = weld_.add(p);
            if (out_.positions.size() > before) {
                const aiColor4D c = m.HasVertexColors(0) ? m.mColors[0][i] : aiColor4D(1, 1, 1, 1);
                colours_.push_back({double(c.r), double(c.g), double(c.b)});
            }
            if (m.HasNormals()) {
                const raw_vec3 n = apply_normal(t, m.mNormals[i]);
                out_.normals.push_back({n.x * flip, n.y * flip, n.z * flip});
            }
        }
        for (unsigned f = 0; f < m.mNumFaces; ++f) {
            const aiFace& face = m.mFaces[f];
            if (face.mNumIndices != 3) continue;  // points and lines: nothing to fill
            unsigned c[3] = {face.mIndices[0], face.mIndices[1], face.mIndices[2]};
            if (mirrored) std::swap(c[1], c[2]);
            for (unsigned k : c) {
                if (k >= m.mNumVertices) {
                    err = located(name_, 0, "a face index is out of range");
                    return false;
                }
                out_.triangles.push_back(position_of[k]);
                corner_normal_.push_back(m.HasNormals() ? std::int32_t(normal_base + k) : -1);
            }
        }
        return true;
    }

    void finish() {
        if (all_normals_) out_.corner_normals = std::move(corner_normal_);
        else out_.normals.clear();
        if (all_colours_) out_.colors = std::move(colours_);
    }

private:
    raw_mesh& out_;
    const std::string& name_;
    vertex_welder weld_;
    std::vector<std::int32_t> corner_normal_;
    std::vector<raw_vec3> colours_;
    bool all_normals_ = true, all_colours_ = true;
};

// Walks the node tree (iteratively: a file cannot overflow the stack), depth first in file order.
bool join_scene(const aiScene& s, const std::string& name, mesh_selection meshes, raw_mesh& out, std::string& err) {
    out = raw_mesh{};
    scene_joiner join(out, name);
    std::vector<std::pair<const aiNode*, mat34>> todo;
    if (s.mRootNode) todo.push_back({s.mRootNode, from_ai(s.mRootNode->mTransformation)});
    std::size_t placed = 0;
    while (!todo.empty()) {
        const auto [node, t] = todo.back();
        todo.pop_back();
        for (unsigned i = 0; i < node->mNumMeshes; ++i) {
            if (node->mMeshes[i] >= s.mNumMeshes) continue;
            if (meshes == mesh_selection::first && placed > 0) break;
            if (!join.add(*s.mMeshes[node->mMeshes[i]], t, err)) return false;
            ++placed;
        }
        for (unsigned i = node->mNumChildren; i-- > 0;)  // reversed: the first child is taken first
            todo.push_back({node->mChildren[i], t * from_ai(node->mChildren[i]->mTransformation)});
    }
    join.finish();
    if (out.triangles.empty()) {
        err = located(name, 0, placed == 0 ? "no meshes (a scene without geometry, or points and lines only)"
                                           : "no triangles (points and lines only)");
        return false;
    }
    return true;
}

// Triangulate; points and lines are removed (SortByPType with the remove property); the structure is
// validated so a broken file is refused with a reason instead of read wrongly.
constexpr unsigned import_flags = aiProcess_Triangulate | aiProcess_SortByPType | aiProcess_ValidateDataStructure;

void configure(Assimp::Importer& imp) {
    imp.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
}

std::string refusal(const Assimp::Importer& imp) {
    const std::string why = imp.GetErrorString();
    return "assimp cannot read it: " + (why.empty() ? std::string("unknown error") : why);
}

} // namespace

bool read_with_assimp(const std::string& path, mesh_selection meshes, raw_mesh& out, std::vector<std::string>&,
                      std::string& err, std::size_t bytes) {
    const auto work = [&](raw_mesh& m, std::string& e) {
        try {
            Assimp::Importer imp;
            configure(imp);
            const aiScene* s = imp.ReadFile(path, import_flags);
            if (!s) {
                e = located(path, 0, refusal(imp));
                return false;
            }
            return join_scene(*s, path, meshes, m, e);
        } catch (const std::exception& x) {  // assimp reports through null; memory exhaustion still throws
            e = located(path, 0, std::string("assimp failed: ") + x.what());
            return false;
        }
    };
    return run_isolated(work, path, parse_time_limit(bytes), out, err);
}

bool parse_with_assimp(std::string_view data, const std::string& name, mesh_selection meshes, raw_mesh& out,
                       std::vector<std::string>&, std::string& err, double seconds) {
    if (data.empty()) {
        err = located(name, 0, "the file is empty");
        return false;
    }
    const std::size_t dot = name.find_last_of('.');
    const bool extension = dot != std::string::npos && name.find('/', dot) == std::string::npos;
    const std::string hint = extension ? name.substr(dot + 1) : "";
    const auto work = [&](raw_mesh& m, std::string& e) {
        try {
            Assimp::Importer imp;
            configure(imp);
            const aiScene* s = imp.ReadFileFromMemory(data.data(), data.size(), import_flags, hint.c_str());
            if (!s) {
                e = located(name, 0, refusal(imp));
                return false;
            }
            return join_scene(*s, name, meshes, m, e);
        } catch (const std::exception& x) {
            e = located(name, 0, std::string("assimp failed: ") + x.what());
            return false;
        }
    };
    return run_isolated(work, name, seconds > 0 ? seconds : parse_time_limit(data.size()), out, err);
}

} // namespace q3d::sim
