// Internal: generic handlers for element-wise instructions. Each applies a functor to every
// component of every lane (the compiler vectorizes the fixed-length lane loop) and writes
// through writeLanes(), which blends when lanes have diverged.
#pragma once
#include <cstdint>

#include "interpreter/decoder.hpp"
#include "interpreter/exec_state.hpp"

namespace pipette::interp {

template <class T, class R, class Op>
void unaryHandler(ExecState& s, const Instruction& in) {
  const T* a = s.creg<T>(in.a);
  writeLanes<R>(s, in.result, in.n,
                [a](uint32_t c, uint32_t l) { return Op::apply(a[c * kLanes + l]); });
}

template <class T, class R, class Op>
void binaryHandler(ExecState& s, const Instruction& in) {
  const T* a = s.creg<T>(in.a);
  const T* b = s.creg<T>(in.b);
  writeLanes<R>(s, in.result, in.n, [a, b](uint32_t c, uint32_t l) {
    return Op::apply(a[c * kLanes + l], b[c * kLanes + l]);
  });
}

// Second operand is a scalar applied to every component (OpVectorTimesScalar and the
// GLSL.std.450 forms whose scalar operand was not expanded).
template <class T, class R, class Op>
void binaryScalarHandler(ExecState& s, const Instruction& in) {
  const T* a = s.creg<T>(in.a);
  const T* b = s.creg<T>(in.b);
  writeLanes<R>(s, in.result, in.n, [a, b](uint32_t c, uint32_t l) {
    return Op::apply(a[c * kLanes + l], b[l]);
  });
}

template <class T, class R, class Op>
void ternaryHandler(ExecState& s, const Instruction& in) {
  const T* a = s.creg<T>(in.a);
  const T* b = s.creg<T>(in.b);
  const T* c3 = s.creg<T>(in.c);
  writeLanes<R>(s, in.result, in.n, [a, b, c3](uint32_t c, uint32_t l) {
    size_t i = c * kLanes + l;  // size_t: a uint32_t index could wrap, which stops vectorization
    return Op::apply(a[i], b[i], c3[i]);
  });
}

// Lowers "result = op(operand 3, operand 4, ...)" with `operands` value operands.
inline Instruction& emitElementwise(Decoder& d, const RawInstruction& ri, Handler h,
                                    int operands) {
  Instruction& in = d.emit(ri, h, d.defineResult(ri.operand(1), ri.operand(2)));
  in.n = d.type(ri.operand(1)).words;
  if (operands > 0) in.a = d.reg(ri.operand(3));
  if (operands > 1) in.b = d.reg(ri.operand(4));
  if (operands > 2) in.c = d.reg(ri.operand(5));
  return in;
}

}  // namespace pipette::interp
