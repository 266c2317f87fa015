// Runs a function on a fresh thread with a large stack and waits for it. glslang's parser and
// its AST walks recurse once per nesting level, and thousands of nested calls overflow the
// default 8 MB; the large stack is reserved address space, only touched pages cost memory.
#pragma once
#include <cstddef>
#include <functional>

namespace pipette::frontend {

inline constexpr size_t kCompilerStackBytes = size_t(512) << 20;

// Runs `work` to completion on a thread with `stackBytes` of stack. If no such thread can be
// made, runs it on the calling thread.
void runWithLargeStack(const std::function<void()>& work, size_t stackBytes = kCompilerStackBytes);

}  // namespace pipette::frontend
