#pragma once
// Small HTML helpers shared by the report pages.
#include <string>
#include <string_view>

namespace c3d::grader {

std::string html_escape(std::string_view s);
/// The page's head with the report's style sheet, and its end.
std::string html_page_start(const std::string& title);
std::string html_page_end();
/// A status as a coloured cell: correct green, static amber, wrong red, missing grey.
std::string status_cell(std::string_view status);

}  // namespace c3d::grader
