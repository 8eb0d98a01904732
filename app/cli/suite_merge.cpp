#include "app/cli/suite_merge.hpp"

#include <tinyxml2.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>

#include "app/core/exit_codes.hpp"
#include "app/core/atomic_file.hpp"
#include "app/sweep/envelope.hpp"
#include "app/sweep/envelope_command.hpp"
#include "app/core/errors.hpp"
#include "app/suite_report/junit.hpp"
#include "app/sweep/sweep.hpp"

namespace rh1 {
namespace {

namespace fs = std::filesystem;

using namespace exit_code;  // NOLINT: the codes read as words here

// The suite name of the first JUnit input (so a merged file reads like a shard's).
std::string firstSuiteName(const std::string& path) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS || !doc.RootElement()) return "suite";
  const char* name = doc.RootElement()->Attribute("name");
  return name && *name ? name : "suite";
}

// Copies every file of the report directories into `out` (temporary name + rename).
int copyReports(const std::vector<std::string>& dirs, const std::string& out) {
  std::map<std::string, std::string> source;  // file name -> input directory
  std::vector<std::pair<fs::path, fs::path>> copies;
  for (const auto& dir : dirs) {
    std::error_code ec;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
      const std::string name = it->path().filename().string();
      if (!it->is_regular_file() || name.empty() || name[0] == '.' ||
          name.find(".tmp.") != std::string::npos)
        continue;  // hidden files and unfinished atomic writes
      auto [pos, inserted] = source.emplace(name, dir);
      if (!inserted)
        throw InputError(it->path().string(),
                         "also in " + pos->second + " (do the shards overlap?)");
      copies.emplace_back(it->path(), fs::path(out) / name);
    }
    if (ec) throw InputError(dir, "cannot read the directory: " + ec.message());
  }
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw InputError(out, "cannot create the output directory: " + ec.message());
  for (const auto& [from, to] : copies) {
    const fs::path temp = to.string() + ".tmp." + std::to_string(::getpid());
    fs::copy_file(from, temp, fs::copy_options::overwrite_existing, ec);
    if (!ec) fs::rename(temp, to, ec);
    if (ec) {
      fs::remove(temp);
      throw std::runtime_error(to.string() + ": cannot copy " + from.string() + ": " +
                               ec.message());
    }
  }
  return static_cast<int>(copies.size());
}

}  // namespace

int mergeCommand(const MergeArgs& a) {
  try {
    // sort the inputs by kind
    std::vector<std::string> junits, dirs, csvs, envelopes;
    for (const auto& in : a.inputs) {
      std::error_code ec;
      if (fs::is_directory(in, ec))
        dirs.push_back(in);
      else if (fs::path(in).extension() == ".xml")
        junits.push_back(in);
      else if (fs::path(in).extension() == ".csv")
        csvs.push_back(in);
      else if (fs::path(in).extension() == ".json")
        envelopes.push_back(in);
      else
        throw InputError(in,
                         "not a JUnit file (*.xml), a report directory, a sweep CSV or an "
                         "envelope JSON");
    }
    auto pair = [](const std::vector<std::string>& ins, const std::string& out, const char* kind,
                   const char* flag) {
      if (!ins.empty() && out.empty())
        throw InputError("", std::string(kind) + " inputs need " + flag);
      if (ins.empty() && !out.empty())
        throw InputError("", std::string(flag) + " given but no " + kind + " inputs");
    };
    pair(junits, a.junit, "JUnit (*.xml)", "--junit OUT.xml");
    pair(dirs, a.out_dir, "report directory", "--out DIR");
    pair(csvs, a.csv, "sweep CSV (*.csv)", "--csv OUT.csv");
    pair(envelopes, a.envelope, "envelope (*.json)", "--envelope OUT.json");

    if (!junits.empty()) {
      const std::string merged = mergeJunitFiles(junits, firstSuiteName(junits.front()));
      writeFileAtomically(a.junit, merged);
      std::cout << "merged " << junits.size() << " JUnit files into " << a.junit << '\n';
    }
    if (!csvs.empty()) {
      writeFileAtomically(a.csv, mergeSweepCsv(csvs));
      std::cout << "merged " << csvs.size() << " sweep CSVs into " << a.csv << '\n';
    }
    if (!envelopes.empty()) {
      std::vector<nlohmann::json> parts;
      for (const auto& path : envelopes) {
        std::ifstream in(path);
        if (!in) throw InputError(path, "cannot read the file");
        try {
          parts.push_back(nlohmann::json::parse(in));
        } catch (const nlohmann::json::exception& e) {
          throw InputError(path, std::string("not JSON: ") + e.what());
        }
      }
      writeFileAtomically(a.envelope, mergeEnvelopeJson(parts, envelopes).dump(2) + "\n");
      std::cout << "merged " << envelopes.size() << " envelope JSONs into " << a.envelope << '\n';
      const std::string png = fs::path(a.envelope).replace_extension(".png").string();
      const std::string warning = plotEnvelope(a.envelope, png);
      if (!warning.empty())
        std::cerr << "rh1bench: " << png << ": warning: " << warning << std::endl;
      else
        std::cout << "plotted " << png << '\n';
    }
    if (!dirs.empty()) {
      const int n = copyReports(dirs, a.out_dir);
      std::cout << "copied " << n << " files from " << dirs.size() << " directories into "
                << a.out_dir << '\n';
    }
    return kOk;
  } catch (const InputError& e) {
    std::cerr << "rh1bench: " << e.what() << std::endl;
    return kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "rh1bench: internal error: " << e.what() << std::endl;
    return kInternal;
  }
}

}  // namespace rh1
