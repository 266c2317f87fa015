// The asset readers' fuzz entries (fuzz_entries.hpp): OBJ, PNG and JPEG. The readers take
// paths, so each input is written to the scratch folder first.
#include "pipeline/assets/image_io.hpp"
#include "pipeline/assets/jpeg_reader.hpp"
#include "pipeline/assets/mesh.hpp"
#include "tests/fuzz/fuzz_entries.hpp"
#include "tests/fuzz/scratch_directory.hpp"

namespace pipette::fuzz {

void fuzzObjReader(Bytes input) {
  try {
    (void)pipeline::loadObj(scratch().write("input.obj", input));
  } catch (const pipeline::MeshError&) {
  }
}

void fuzzPngReader(Bytes input) {
  try {
    (void)pipeline::readPng(scratch().write("input.png", input));
  } catch (const pipeline::ImageIoError&) {
  }
}

void fuzzJpegReader(Bytes input) {
  try {
    (void)pipeline::readJpeg(scratch().write("input.jpg", input));
  } catch (const pipeline::ImageIoError&) {
  }
}

}  // namespace pipette::fuzz
