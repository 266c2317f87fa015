// How each pointer parameter is passed. glslang passes every non-opaque argument as a pointer
// to a fresh copy (`param`), so a parameter can just as well be a copy in a register of the
// callee's own, its home: the call copies the argument's words there (from the one address
// every lane would hold), and inside the callee the parameter is a variable at a known place,
// read and written without any pointer arithmetic. That is exact when nothing can tell the
// copy from the original: the callee only reads the parameter, or it writes it (an `in`
// parameter used as a local) and the argument is a copy the caller never reads again. An
// out or inout parameter, or one whose argument is not a variable known when decoding, stays
// a pointer.
#include <algorithm>
#include <functional>

#include "interpreter/decode_internal.hpp"

namespace pipette::interp {

namespace {

// Where a pointer of one function body comes from: a variable of its own (or a read-only
// global) through constant indices, one of its pointer parameters, or somewhere else.
struct PointerRoot {
  enum class Kind : uint8_t { Other, Variable, Parameter } kind = Kind::Other;
  uint32_t id = 0;         // the variable's id, or the parameter's index
  bool constant = true;    // every index on the way is a constant
};

}  // namespace

void ModuleDecoder::chooseParameterHomes(const std::vector<RawFunction>& functions) {
  Module& m = d_.module();
  std::unordered_map<uint32_t, uint32_t> indexOf;
  for (uint32_t f = 0; f < functions.size(); ++f) indexOf[functions[f].id] = f;
  std::unordered_map<uint32_t, uint32_t> globalStorage;  // read-only globals: id -> storage class
  for (const RawInstruction& ri : raw_)
    if (ri.op == spv::OpVariable && readOnlyStorage(ri.operand(3))) globalStorage[ri.operand(2)] = ri.operand(3);
  homed_.assign(functions.size(), {});
  std::vector<std::vector<bool>> written(functions.size());
  // deadAfter: the argument is a variable of the caller stored whole just before the call,
  // in the call's block, and referred to by nothing after it (glslang's copy of an `in`
  // argument): what the callee writes into it is never read.
  struct CallArgument {
    uint32_t caller, callee, parameter;
    PointerRoot root;
    const RawInstruction* call;
    bool deadAfter;
  };
  std::vector<CallArgument> arguments;
  struct Passes { uint32_t caller, parameter, callee, calleeParameter; };  // a parameter handed on
  std::vector<Passes> handedOn;
  for (uint32_t f = 0; f < functions.size(); ++f) {
    const RawFunction& rf = functions[f];
    homed_[f].assign(rf.parameters.size(), false);
    written[f].assign(rf.parameters.size(), false);
    std::unordered_map<uint32_t, PointerRoot> roots;
    for (uint32_t p = 0; p < rf.parameters.size(); ++p)
      if (m.types[rf.parameters[p]->operand(1)].kind == TypeKind::Pointer)
        roots[rf.parameters[p]->operand(2)] = {PointerRoot::Kind::Parameter, p, true};
    auto rootOf = [&](uint32_t id) {
      auto it = roots.find(id);
      if (it != roots.end()) return it->second;
      if (globalStorage.count(id)) return PointerRoot{PointerRoot::Kind::Variable, id, true};
      return PointerRoot{};
    };
    std::unordered_map<uint32_t, std::vector<const RawInstruction*>> references;  // local -> in order
    std::unordered_map<uint32_t, uint32_t> blockOfLocal;  // local -> its only block, ~0u for several
    const size_t firstArgument = arguments.size();
    for (uint32_t bi = 0; bi < rf.blocks.size(); ++bi)
      for (const RawInstruction* ri : rf.blocks[bi].instructions) {
        for (uint32_t i = 1; i < ri->wordCount; ++i) {
          auto r = roots.find(ri->w[i]);
          if (r == roots.end() || r->second.kind != PointerRoot::Kind::Variable || globalStorage.count(r->second.id)) continue;
          auto& list = references[r->second.id];
          if (list.empty() || list.back() != ri) list.push_back(ri);
          auto [at, fresh] = blockOfLocal.emplace(r->second.id, bi);
          if (!fresh && at->second != bi) at->second = ~0u;
        }
        switch (ri->op) {
          case spv::OpVariable:
            roots[ri->operand(2)] = {PointerRoot::Kind::Variable, ri->operand(2), true};
            break;
          case spv::OpAccessChain: case spv::OpInBoundsAccessChain: case spv::OpCopyObject: {
            if (m.types[ri->operand(1)].kind != TypeKind::Pointer) break;
            PointerRoot root = rootOf(ri->operand(3));
            for (uint32_t i = 4; i < ri->wordCount; ++i) root.constant = root.constant && d_.constWords.count(ri->w[i]);
            roots[ri->operand(2)] = root;
            break;
          }
          case spv::OpStore: case spv::OpCopyMemory:
            if (PointerRoot r = rootOf(ri->operand(1)); r.kind == PointerRoot::Kind::Parameter) written[f][r.id] = true;
            break;
          case spv::OpExtInst:  // modf and frexp write their second result through a pointer
            for (uint32_t i = 5; i < ri->wordCount; ++i)
              if (PointerRoot r = rootOf(ri->w[i]); r.kind == PointerRoot::Kind::Parameter) written[f][r.id] = true;
            break;
          case spv::OpFunctionCall: {
            auto callee = indexOf.find(ri->operand(3));
            if (callee == indexOf.end()) break;
            for (uint32_t i = 4; i < ri->wordCount; ++i) {
              const uint32_t p = i - 4;
              if (p >= functions[callee->second].parameters.size()) break;
              if (m.types[functions[callee->second].parameters[p]->operand(1)].kind != TypeKind::Pointer) continue;
              const PointerRoot root = rootOf(ri->w[i]);
              arguments.push_back({f, callee->second, p, root, ri, false});
              if (root.kind == PointerRoot::Kind::Parameter) handedOn.push_back({f, root.id, callee->second, p});
            }
            break;
          }
          default:
            break;
        }
      }
    for (size_t i = firstArgument; i < arguments.size(); ++i) {
      CallArgument& a = arguments[i];
      if (a.root.kind != PointerRoot::Kind::Variable || globalStorage.count(a.root.id)) continue;
      const auto& list = references[a.root.id];
      const RawInstruction* first = list.empty() ? nullptr : list.front();
      a.deadAfter = blockOfLocal[a.root.id] != ~0u && first->op == spv::OpStore && first->operand(1) == a.root.id &&
                    list.back() == a.call;
    }
  }
  // A parameter handed on to a callee that writes it is written too (GLSL has no recursion:
  // this settles within as many rounds as calls nest).
  for (bool changed = true; changed;) {
    changed = false;
    for (const Passes& h : handedOn)
      if (written[h.callee][h.calleeParameter] && !written[h.caller][h.parameter])
        changed = written[h.caller][h.parameter] = true;
  }
  // Callers before callees, so that a parameter handed on from a homed one is known first.
  std::vector<uint32_t> order, state(functions.size(), 0);
  std::vector<std::vector<uint32_t>> callees(functions.size());
  for (const CallArgument& a : arguments) callees[a.caller].push_back(a.callee);
  std::function<void(uint32_t)> visit = [&](uint32_t f) {  // post-order; recursion is refused later
    if (state[f]) return;
    state[f] = 1;
    for (uint32_t c : callees[f]) visit(c);
    order.push_back(f);
  };
  for (uint32_t f = 0; f < functions.size(); ++f) visit(f);
  std::reverse(order.begin(), order.end());
  for (uint32_t g : order)
    for (uint32_t p = 0; p < functions[g].parameters.size(); ++p) {
      if (m.types[functions[g].parameters[p]->operand(1)].kind != TypeKind::Pointer) continue;
      bool homeable = true;
      for (const CallArgument& a : arguments) {
        if (a.callee != g || a.parameter != p) continue;
        const bool known = a.root.constant &&
                           (a.root.kind == PointerRoot::Kind::Variable ||
                            (a.root.kind == PointerRoot::Kind::Parameter && homed_[a.caller][a.root.id]));
        homeable = homeable && known && (!written[g][p] || a.deadAfter);
      }
      homed_[g][p] = homeable;
    }
  // A copy is only the same as the variable while nothing else writes the variable: not when
  // the same call also passes (part of) it to another parameter and either one is written.
  for (const CallArgument& a : arguments) {
    if (!homed_[a.callee][a.parameter]) continue;
    for (const CallArgument& b : arguments)
      if (&a != &b && b.call == a.call && b.root.kind == a.root.kind && b.root.id == a.root.id &&
          (written[a.callee][a.parameter] || written[b.callee][b.parameter]))
        homed_[a.callee][a.parameter] = false;
  }
}

}  // namespace pipette::interp
