#pragma once
// Small pieces the text readers share (the digitizer readers here, the DOF-sequence reader of
// bodymodel::tracking).
#include <string>
#include <string_view>
#include <vector>

namespace bodymodel {

// `token` quoted for an error message: control and non-ASCII bytes escaped, long tokens cut.
std::string quotedToken(std::string_view token);

// The field delimiter a CSV header row uses: ';' (then ',' is a decimal comma), tab, or ','.
char detectCsvDelimiter(std::string_view header);

// Splits one CSV row at `delimiter` into fields, each trimmed of blanks; a "double quoted"
// field may hold the delimiter and "" (a quote), and keeps its blanks. False when a quote is not
// closed, or text other than blanks follows a closing quote.
bool splitCsvRow(std::string_view row, char delimiter, std::vector<std::string>& fields);

}  // namespace bodymodel
