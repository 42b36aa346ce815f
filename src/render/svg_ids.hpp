// Cairo names an SVG's root group and its embedded images after a process-wide surface counter ("surface1987",
// "image1991"), so a document's bytes would depend on everything drawn before it in the process — on the order
// figures are rendered in, and on the thread count when they are rendered in parallel. These ids are renumbered
// per document, in the order the document defines them.
#pragma once

#include <string>

namespace whirl {

// Each id="surface<N>" / id="image<N>" of the document, and every "#surface<N>" / "#image<N>" reference to it,
// renumbered 1, 2, … per prefix in order of definition. The rest of the document is untouched.
std::string number_svg_ids(const std::string& svg);

}  // namespace whirl
