// The scene parser's fuzz entry (fuzz_entries.hpp): a scene file parsed from memory under a
// path in the scratch folder, so its relative paths find nothing outside it.
#include <string>

#include "pipeline/scene/scene_file.hpp"
#include "tests/fuzz/fuzz_entries.hpp"
#include "tests/fuzz/scratch_directory.hpp"

namespace pipette::fuzz {

void fuzzSceneParser(Bytes input) {
  try {
    std::string_view text(reinterpret_cast<const char*>(input.data()), input.size());
    (void)pipeline::parseScene(text, scratch().pathOf("scene.toml"));
  } catch (const pipeline::SceneError&) {
  }
}

}  // namespace pipette::fuzz
