// data: URIs, so the HTML report carries its images and downloads inline and references nothing outside.
#pragma once

#include <string>
#include <string_view>

namespace whirl {

std::string base64(std::string_view bytes);
std::string data_uri(std::string_view mime, std::string_view bytes);  // "data:<mime>;base64,…"

}  // namespace whirl
