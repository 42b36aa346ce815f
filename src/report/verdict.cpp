#include "report/verdict.hpp"

namespace whirl {

const char* to_string(Verdict v) {
  switch (v) {
    case Verdict::reproduced: return "reproduced";
    case Verdict::partly_reproduced: return "partly reproduced";
    case Verdict::not_found: return "not found";
    case Verdict::shown: return "shown";
  }
  return "not found";
}

const char* css_class(Verdict v) {
  switch (v) {
    case Verdict::reproduced: return "reproduced";
    case Verdict::partly_reproduced: return "partial";
    case Verdict::not_found: return "not-found";
    case Verdict::shown: return "beyond";
  }
  return "not-found";
}

}  // namespace whirl
