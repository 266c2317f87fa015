// Malformed SPIR-V through the C++ API: spirvModuleProblem (what `pipette compile --spirv`
// checks) names what is wrong with each binary of the hostile corpus, and the interpreter's
// decodeModule refuses the same words with an error instead of crashing.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "frontend/spirv_validator.hpp"
#include "interpreter/module.hpp"

namespace pipette::pipeline {
namespace {

std::vector<uint8_t> readCorpusFile(const std::string& name) {
  std::ifstream in(std::string(PIPETTE_SOURCE_DIR) + "/tests/inputs/hostile/" + name, std::ios::binary);
  EXPECT_TRUE(in) << name;
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string problemOf(const std::string& name) {
  std::vector<uint8_t> bytes = readCorpusFile(name);
  std::vector<uint32_t> words;
  return frontend::spirvModuleProblem(bytes, words).value_or("");
}

std::vector<uint32_t> wordsOf(const std::string& name) {
  std::vector<uint8_t> bytes = readCorpusFile(name);
  std::vector<uint32_t> words(bytes.size() / 4);
  std::memcpy(words.data(), bytes.data(), words.size() * 4);
  return words;
}

TEST(MalformedSpirv, EachProblemIsNamed) {
  EXPECT_NE(problemOf("empty.spv").find("the file is empty"), std::string::npos);
  EXPECT_NE(problemOf("odd_length.spv").find("22 bytes, not a whole number of 32-bit words"), std::string::npos);
  EXPECT_NE(problemOf("wrong_magic.spv").find("byte 0: the magic number is 0xdeadbeef"), std::string::npos);
  EXPECT_NE(problemOf("truncated.spv").find("fewer than SPIR-V's 5-word header"), std::string::npos);
  EXPECT_NE(problemOf("bad_id.spv").find("ID '11[%11]' has not been defined"), std::string::npos) << problemOf("bad_id.spv");
  EXPECT_NE(problemOf("id_over_bound.spv").find("must be less than the ID bound"), std::string::npos);
  EXPECT_NE(problemOf("invalid_store_type.spv").find("OpStore Pointer <id>"), std::string::npos);
  EXPECT_EQ(problemOf("valid/white.spv"), "");
}

// The decoder is the interpreter's own API: given unvalidated words it refuses them, it does
// not read past the end or index by an id beyond the bound.
TEST(MalformedSpirv, DecoderRefusesWithoutCrashing) {
  for (const char* name : {"empty.spv", "truncated.spv", "wrong_magic.spv", "id_over_bound.spv"}) {
    interp::DecodeResult r = interp::decodeModule(wordsOf(name));
    EXPECT_TRUE(r.error.has_value()) << name;
    EXPECT_FALSE(r.module) << name;
  }
  interp::DecodeResult valid = interp::decodeModule(wordsOf("valid/white.spv"));
  EXPECT_FALSE(valid.error.has_value()) << valid.error->message;
}

}  // namespace
}  // namespace pipette::pipeline
