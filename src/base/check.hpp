// WHIRL_ASSERT(condition, message): an invariant of whirl's own code, never a check of the user's input (that
// is StudyError, exit 2) nor of where the physics goes (that is a classified result). A failed assertion is a
// bug: whirl prints where it failed, the condition and the message on stderr and aborts. It is checked in
// every build type, Release included: the conditions are cheap, and a report built on a broken invariant
// would be silently wrong.
//
// WHIRL_DEBUG_ASSERT(condition, message): the same, for invariants of the hot core that are checked once per
// step or per Newton iterate (finite states, monotone time, events inside their step, iterates within their
// bound). It compiles to nothing unless WHIRL_DEBUG_ASSERTS is defined — the CMake option of that name, on in
// the sanitizer builds of scripts/sanitize — so that the Release hot path pays nothing for it.
#pragma once

#include <string_view>

namespace whirl {

[[noreturn]] void assertion_failed(const char* condition, std::string_view message, const char* file, int line);

}  // namespace whirl

#define WHIRL_ASSERT(condition, message) \
  ((condition) ? static_cast<void>(0) : ::whirl::assertion_failed(#condition, (message), __FILE__, __LINE__))

#ifdef WHIRL_DEBUG_ASSERTS
#define WHIRL_DEBUG_ASSERT(condition, message) WHIRL_ASSERT(condition, message)
#else
#define WHIRL_DEBUG_ASSERT(condition, message) static_cast<void>(0)
#endif
