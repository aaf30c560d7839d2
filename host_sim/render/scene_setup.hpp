// host_sim/render/scene_setup.hpp - the standard scene around a unit-size mesh, as lib/ inputs.
//
// Camera, built-in scenes (camera.framed false): at +z looking at the origin, vertical field of view 40
// degrees, distance 3.1 units, so a mesh fitted into [-1, 1]^3 (after undoing its `scale`) fills most of
// a square frame at any turn; model: rotation about +y by `turn`, then the mesh's unit fit. Meshes and
// any camera option (camera.framed true): the orbit camera of framing.hpp around the bounding sphere,
// independent of the mesh's scale; the point light then sits 1.5 radii in front of the model centre. Lights (view space): one white-ish
// directional light from the upper left front and one warm point light up right in front; a viewer
// at infinity. Material: terracotta diffuse, white-ish specular, the given shininess.
// Both the lib/ render and the double reference read the scene from here, so they see the same one.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "q3d/geometry/pipeline.hpp"
#include "q3d/shade/setup.hpp"
#include "q3d/shade/specular.hpp"
#include "q3d/shade/vertex.hpp"
#include "render/framing.hpp"
#include "scenes/host_mesh.hpp"

namespace q3d::sim {

inline constexpr int scene_max_lights = 4;

// Holds the specular table's storage: not copyable (the table points into it); fill it in place.
struct scene_setup {
    scene_setup() = default;
    scene_setup(const scene_setup&) = delete;
    scene_setup& operator=(const scene_setup&) = delete;

    q3d::mesh mesh;
    shade::shade_transform st{};
    shade::light_set<scene_max_lights> lights{};
    shade::material mat{};
    shade::lighting<scene_max_lights> lt{};
    draw_config cfg{};
    std::vector<std::uint16_t> spec_storage;
    shade::specular_table spec{};
};

// The specular table has shade::recommended_specular_bits(shininess) bits (4 KB at n <= 40, 8 KB at
// n <= 160, up to 64 KB at n = 1024; see q3d/shade/specular.hpp).

// The fill lights a scene may add to its key light (directional, from the front half): with them a
// triangle can be lit by several directional lights at once (adaptive's 3x3 diffuse form).
inline constexpr int max_fill_lights = 2;

struct scene_params {
    int width = 240, height = 240;
    std::uint16_t turn = 0;
    int shininess = 32;
    bool point_light = true;
    bool cull_back = true;
    bool two_sided = false;  // light the back of a face as its front (feature_two_sided)
    bool local_viewer = false;
    int fill_lights = 0;     // 0..max_fill_lights more directional lights (scene_setup.cpp)
    int turn_axis = 1;       // 0, 1, 2: the model turns about x, y, z
    camera_params camera;
};

// Fills `out` in place. False + err on a library status (a bad size, shininess out of range, ...).
bool make_scene_setup(const host_mesh& m, const scene_params& p, scene_setup& out, std::string& err);

} // namespace q3d::sim
