// The rules on a scenario element's children, each an InputError at the offending line: only
// known children, some only once, and leaves without any.
#pragma once

#include <tinyxml2.h>

#include <functional>
#include <map>
#include <set>
#include <string>

namespace rh1 {

using ChildHandlers = std::map<std::string, std::function<void(const tinyxml2::XMLElement*)>>;

// Visits the child elements in file order, rejecting names without a handler.
void forEachChild(const tinyxml2::XMLElement* parent, const std::string& file,
                  const ChildHandlers& handlers);

// Rejects a second element of the same name; `seen` holds the names met so far.
void onlyOnce(const tinyxml2::XMLElement* e, const std::string& file, std::set<std::string>& seen);

// Rejects any child element of `e`.
void noChildren(const tinyxml2::XMLElement* e, const std::string& file);

}  // namespace rh1
