#include "app/suite/suite_discovery.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <filesystem>
#include <map>

#include "app/core/errors.hpp"

namespace rh1 {
namespace {

namespace fs = std::filesystem;

bool hidden(const fs::path& relative) {
  for (const auto& part : relative)
    if (!part.empty() && part.string()[0] == '.') return true;
  return false;
}

}  // namespace

std::vector<SuiteEntry> discoverScenarios(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError(dir, "not a directory");

  // every *.xml file, by relative path
  std::vector<std::string> keys;
  fs::recursive_directory_iterator it(dir, fs::directory_options::skip_permission_denied, ec);
  if (ec) throw InputError(dir, "cannot read the directory: " + ec.message());
  for (; it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (ec) throw InputError(dir, "cannot read the directory: " + ec.message());
    const fs::path relative = it->path().lexically_relative(dir);
    if (hidden(relative)) continue;
    if (!it->is_regular_file(ec) || it->path().extension() != ".xml") continue;
    keys.push_back(relative.generic_string());
  }
  std::sort(keys.begin(), keys.end());

  // keep the scenarios; their names must be unique
  std::vector<SuiteEntry> entries;
  std::map<std::string, std::string> file_of_name;
  for (const auto& key : keys) {
    SuiteEntry e{key, (fs::path(dir) / key).string(), fs::path(key).stem().string()};
    tinyxml2::XMLDocument doc;
    if (doc.LoadFile(e.file.c_str()) == tinyxml2::XML_SUCCESS) {
      const tinyxml2::XMLElement* root = doc.RootElement();
      if (!root || std::string(root->Name()) != "scenario") continue;
      const char* name = root->Attribute("name");
      // an invalid name is the child's error to report; keep the stem for file names
      if (name && *name && std::string(name).find_first_of("/\\ \t\n") == std::string::npos)
        e.name = name;
      e.duration_s = root->DoubleAttribute("duration", 0);
      const char* expect = root->Attribute("expect");
      e.expect_fail = expect && std::string(expect) == "fail";
    }
    auto [pos, inserted] = file_of_name.emplace(e.name, e.file);
    if (!inserted) {
      throw InputError(e.file, "scenario name '" + e.name + "' is also used by " + pos->second +
                                   " (names must be unique within a suite)");
    }
    entries.push_back(e);
  }
  return entries;
}

std::string junitClassName(const std::string& suite_name, const std::string& key) {
  std::string dir = fs::path(key).parent_path().generic_string();
  std::replace(dir.begin(), dir.end(), '/', '.');
  return dir.empty() ? suite_name : suite_name + "." + dir;
}

}  // namespace rh1
