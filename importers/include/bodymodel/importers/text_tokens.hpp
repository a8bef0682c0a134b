#pragma once
// Small pieces the text readers share (the digitizer readers here, the DOF-sequence reader of
// bodymodel::tracking).
#include <string>
#include <string_view>

namespace bodymodel {

// `token` quoted for an error message: control and non-ASCII bytes escaped, long tokens cut.
std::string quotedToken(std::string_view token);

// The field delimiter a CSV header row uses: ';' (then ',' is a decimal comma), tab, or ','.
char detectCsvDelimiter(std::string_view header);

}  // namespace bodymodel
