// The session's page, app/view/page/ (index.html and view.js), compiled into the program by
// app/CMakeLists.txt: the only files the server serves.
#pragma once

#include <map>
#include <string>
#include <string_view>

namespace flapsim::view {

struct PageFile {
  std::string_view type;  // Content-Type
  std::string_view body;
};

// By the path it is served at: "/" (index.html), "/view.js".
const std::map<std::string, PageFile>& page_files();

}  // namespace flapsim::view
