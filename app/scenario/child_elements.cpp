#include "app/scenario/child_elements.hpp"

#include "app/core/errors.hpp"

namespace rh1 {

using tinyxml2::XMLElement;

void forEachChild(const XMLElement* parent, const std::string& file,
                  const ChildHandlers& handlers) {
  for (const XMLElement* e = parent->FirstChildElement(); e; e = e->NextSiblingElement()) {
    auto it = handlers.find(e->Name());
    if (it == handlers.end()) {
      throw InputError(
          fileLine(file, e->GetLineNum()),
          std::string("unknown element <") + e->Name() + "> inside <" + parent->Name() + ">");
    }
    it->second(e);
  }
}

void onlyOnce(const XMLElement* e, const std::string& file, std::set<std::string>& seen) {
  if (!seen.insert(e->Name()).second) {
    throw InputError(fileLine(file, e->GetLineNum()),
                     std::string("<") + e->Name() + "> may appear only once");
  }
}

void noChildren(const XMLElement* e, const std::string& file) {
  if (const XMLElement* c = e->FirstChildElement()) {
    throw InputError(fileLine(file, c->GetLineNum()),
                     std::string("unknown element <") + c->Name() + "> inside <" + e->Name() + ">");
  }
}

}  // namespace rh1
