#pragma once
// OpenCV's imgcodecs, opened on first use instead of linked (private). A linked library is
// loaded at every start of the program, and imgcodecs brings some 140 libraries (60–110 ms),
// photos or not; so the reader and the figure writer look up the two functions they need by
// their (Itanium C++ ABI) names in the library opened with dlopen. Both throw an Internal
// error naming the library when it or the function cannot be found.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace bodymodel::photo::detail {

using Decode = cv::Mat (*)(const cv::_InputArray&, int);
using Encode = bool (*)(const std::string&, const cv::_InputArray&, std::vector<unsigned char>&, const std::vector<int>&);

Decode imdecode();  // cv::imdecode(InputArray, int)
Encode imencode();  // cv::imencode(const String&, InputArray, std::vector<uchar>&, const std::vector<int>&)

}  // namespace bodymodel::photo::detail
