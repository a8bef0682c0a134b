#pragma once
// Text for XML and HTML documents the exporters write (the 3MF model, report.html).
#include <string>
#include <string_view>

namespace bodymodel::detail {

// `text` with &, <, >, " and ' written as entities: safe in element content and in attribute
// values of either quote.
std::string xmlEscaped(std::string_view text);

}  // namespace bodymodel::detail
