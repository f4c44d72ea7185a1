#include "html_text.h"

namespace c3d::grader {

std::string html_escape(std::string_view s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string html_page_start(const std::string& title) {
  return "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" + html_escape(title) +
         "</title>\n<style>\n"
         "body{font-family:sans-serif;margin:2em;color:#222}table{border-collapse:collapse;margin:1em 0}"
         "td,th{border:1px solid #bbb;padding:.3em .6em;text-align:left;vertical-align:top}"
         "th{background:#eee}.correct{background:#c8f0c8}.static{background:#ffe3a0}.wrong{background:#f7b9b9}"
         ".missing{background:#ddd}code{font-size:85%}figure{display:inline-block;margin:1em}"
         "</style></head><body>\n";
}

std::string html_page_end() { return "</body></html>\n"; }

std::string status_cell(std::string_view status) {
  return "<td class=\"" + std::string(status) + "\">" + std::string(status) + "</td>";
}

}  // namespace c3d::grader
