// Output paths checked and written safely (output_file.hpp).
#include "pipeline/cli/output_file.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <system_error>

#include "pipeline/cli/commands.hpp"

namespace pipette::cli {
namespace {

namespace fs = std::filesystem;

// Two spellings of one file: the same inode when both exist, else the same normal path.
bool sameFile(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
  return fs::weakly_canonical(a, ec) == fs::weakly_canonical(b, ec);
}

bool startsWithPngSignature(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[8] = {};
  in.read(magic, 8);
  return in.gcount() == 8 && std::string(magic, 8) == "\x89PNG\r\n\x1a\n";
}

// A file the output may replace: a PNG for an image; for a table, a .tsv, .txt or .csv file.
bool isOfKind(const std::string& path, OutputKind kind) {
  if (kind == OutputKind::Png) return startsWithPngSignature(path);
  const std::string ext = fs::path(path).extension().string();
  return ext == ".tsv" || ext == ".txt" || ext == ".csv";
}

const char* kindName(OutputKind kind) { return kind == OutputKind::Png ? "a PNG image" : "a results table"; }

}  // namespace

void checkOutputPath(const std::string& path, const std::string& option, OutputKind kind,
                     const std::vector<std::string>& inputs, std::vector<std::string>& taken, bool force) {
  std::error_code ec;
  if (fs::is_directory(path, ec))
    throw UsageError(option + " " + path + ": is a directory; give the name of the file to write");
  for (const std::string& input : inputs)
    if (!input.empty() && sameFile(path, input))
      throw UsageError(option + " " + path + ": is one of the inputs; write the output somewhere else");
  for (const std::string& other : taken)
    if (sameFile(path, other)) throw UsageError(option + " " + path + ": is already the target of another output");
  if (!force && fs::exists(path, ec) && !isOfKind(path, kind))
    throw UsageError(option + " " + path + ": exists and is not " + kindName(kind) +
                     ", so Pipette will not replace it (give --force to replace it)");
  taken.push_back(path);
}

void writeReplacing(const std::string& path, const std::function<void(const std::string&)>& write) {
  // Beside the target, so the rename stays on one file system and is atomic.
  const fs::path target(path);
  const std::string temporary =
      (target.parent_path() / ("." + target.filename().string() + ".pipette-" + std::to_string(getpid()) + ".tmp")).string();
  std::error_code ec;
  try {
    write(temporary);
    fs::rename(temporary, target, ec);
    if (ec) throw std::runtime_error(path + ": cannot write the file (" + ec.message() + ")");
  } catch (...) {
    fs::remove(temporary, ec);
    throw;
  }
}

}  // namespace pipette::cli
