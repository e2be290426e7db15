#pragma once
/// The page yard-view serves (view/page): plain HTML and JavaScript compiled into the binary,
/// so that nothing is fetched from anywhere else at run time.

#include <span>
#include <string_view>

namespace yard::view {

struct PageFile {
  std::string_view path;          ///< "/", "/view.js", ...
  std::string_view content_type;  ///< "text/html; charset=utf-8", ...
  std::string_view body;
};

/// Every file of the page. Static storage: the views stay valid for the program's life.
std::span<const PageFile> page_files();

}  // namespace yard::view
