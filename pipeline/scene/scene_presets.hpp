// The scenes `pipette render` builds from a command line without a scene file: a vertex +
// fragment pair on one mesh under the default camera and light, and a fragment-only shader on
// a full-screen quad.
#pragma once
#include <optional>
#include <string>

#include "pipeline/scene/scene.hpp"

namespace pipette::pipeline {

constexpr uint32_t kDefaultWidth = 800, kDefaultHeight = 600;

// "sphere", "cube", "torus", "plane" or a path ending in .obj; nullopt otherwise.
std::optional<MeshSpec> meshSpecFromName(const std::string& name);

// The mesh under a camera a little above the equator looking at the origin, a directional
// light from the upper left front, depth testing on, no culling (GL's default). Cubes and
// tori are turned so that more than one face (or the hole) shows.
Scene makeShaderPairScene(const std::string& vertexPath, const std::string& fragmentPath, const MeshSpec& mesh);

// One full-screen object: Shadertoy or Book-of-Shaders style, on black.
Scene makeFragmentOnlyScene(const std::string& fragmentPath);

}  // namespace pipette::pipeline
