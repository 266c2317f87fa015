// The files a command writes: checked before any work (not a directory, not one of the inputs,
// not a file of another kind unless --force), and written to a temporary file beside the target
// that is renamed over it, so a failure leaves the old file or nothing, never half a file.
#pragma once
#include <functional>
#include <string>
#include <vector>

namespace pipette::cli {

// What a command writes, for the check that it only replaces a file of the same kind.
enum class OutputKind { Png, TextTable };

// Throws UsageError when `path` (given with `option`, like "-o") is a directory, names the
// same file as one of `inputs` or as an earlier output in `taken`, or exists and is not of
// `kind` while `force` is off. Adds `path` to `taken`.
void checkOutputPath(const std::string& path, const std::string& option, OutputKind kind,
                     const std::vector<std::string>& inputs, std::vector<std::string>& taken, bool force);

// Calls write(temporaryPath) and renames the temporary file to `path`; on any exception the
// temporary file is removed and the exception passed on, and `path` is as it was.
void writeReplacing(const std::string& path, const std::function<void(const std::string&)>& write);

}  // namespace pipette::cli
