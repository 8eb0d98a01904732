// The results page in a real browser: headless Chromium (Debian's `chromium`) loads the page
// of a small suite from file:// and must show every scenario, the failure's criterion, an
// image and a video whose file exists; its screenshot must not be blank. Chromium is spawned
// without a shell (posix_spawn with an argv), with --no-sandbox (the tests run as root) and
// a timeout. Skipped, saying why, only where Chromium is not installed.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <png.h>
#include <unistd.h>

#include <cstdio>
#include <map>
#include <regex>
#include <sstream>

#include "tests/app/suite/artefacts_test_util.hpp"

namespace rh1 {
namespace {

using ::testing::HasSubstr;
using namespace rh1::testing;

constexpr double kChromiumTimeout_s = 120;

std::string findChromium() {
  std::istringstream path(::getenv("PATH") ? ::getenv("PATH") : "/usr/bin:/bin");
  for (std::string dir; std::getline(path, dir, ':');)
    for (const char* name : {"chromium", "chromium-browser"})
      if (!dir.empty() && ::access((fs::path(dir) / name).c_str(), X_OK) == 0)
        return (fs::path(dir) / name).string();
  return "";
}

// Runs headless Chromium on `url` with extra arguments; stdout into `out`.
ExitStatus chromium(const std::string& exe, const fs::path& profile, std::vector<std::string> args,
                    const std::string& url, const fs::path& out, const fs::path& err) {
  std::vector<std::string> argv = {exe,
                                   "--headless",
                                   "--no-sandbox",  // root in a container: no user namespace
                                   "--disable-gpu",
                                   "--no-first-run",
                                   "--user-data-dir=" + profile.string(),  // no shared profile
                                   "--allow-file-access-from-files"};
  argv.insert(argv.end(), args.begin(), args.end());
  argv.push_back(url);
  return runChild(exe, argv, out.string(), err.string(), kChromiumTimeout_s);
}

// The share of pixels that differ from the most common colour (0: a blank page).
double nonBackgroundShare(const fs::path& png_file, int& width, int& height) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, png_file.c_str())) return -1;
  image.format = PNG_FORMAT_RGB;
  std::vector<unsigned char> pixels(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, pixels.data(), 0, nullptr)) return -1;
  width = static_cast<int>(image.width);
  height = static_cast<int>(image.height);
  std::map<unsigned, long> counts;
  const long n = static_cast<long>(image.width) * image.height;
  for (long i = 0; i < n; ++i)
    ++counts[pixels[3 * i] << 16 | pixels[3 * i + 1] << 8 | pixels[3 * i + 2]];
  long most = 0;
  for (const auto& [colour, count] : counts) most = std::max(most, count);
  return n ? 1.0 - static_cast<double>(most) / n : 0;
}

TEST(Browser, ChromiumShowsTheSuitePage) {
  const std::string exe = findChromium();
  if (exe.empty())
    GTEST_SKIP() << "chromium is not installed (scripts/setup.sh installs Debian's chromium): "
                    "the HTML page was not checked in a browser";

  const fs::path dir = scratchDir("browser"), suite = dir / "suite";
  writeSmallSuite(suite, false);
  const fs::path page = dir / "artefact" / "report.html";
  const BenchRun r = runBench({"suite", suite.string(), "-j", "2", "--out",
                               (dir / "artefact" / "results").string(), "--html", page.string()},
                              dir);
  ASSERT_EQ(r.code, 1) << r.out << r.err;
  ASSERT_TRUE(nonEmptyFile(page)) << r.out << r.err;

  // the DOM as Chromium built it from file://
  const std::string url = "file://" + fs::absolute(page).string();
  const ExitStatus dom =
      chromium(exe, dir / "profile", {"--dump-dom"}, url, dir / "dom.html", dir / "chromium.err");
  ASSERT_TRUE(dom.exited && dom.code == 0) << dom.describe(kChromiumTimeout_s) << '\n'
                                           << fileTail((dir / "chromium.err").string());
  const std::string html = readFile(dir / "dom.html");
  for (const char* name : {"stand", "stand_torque_too_strict"})
    EXPECT_THAT(html, HasSubstr(std::string("id=\"s-") + name + "\"")) << name;
  EXPECT_THAT(html, HasSubstr("<td class=\"criterion\">torque</td>"));
  EXPECT_TRUE(std::regex_search(html, std::regex("<img [^>]*src=\"[^\"]+\\.(png|svg)\"")))
      << "no image in the DOM";

  // every video and image the DOM points at is a file beside the page (relative links)
  std::smatch m;
  const std::regex video("<video [^>]*src=\"([^\"]+)\"");
  ASSERT_TRUE(std::regex_search(html, m, video)) << "no <video> in the DOM";
  const fs::path video_file = page.parent_path() / m[1].str();
  EXPECT_TRUE(nonEmptyFile(video_file)) << video_file;
  EXPECT_EQ(m[1].str().find(':'), std::string::npos) << "not a relative link: " << m[1];
  const std::regex img("<img [^>]*src=\"([^\"]+)\"");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), img); it != std::sregex_iterator();
       ++it)
    EXPECT_TRUE(nonEmptyFile(page.parent_path() / (*it)[1].str())) << (*it)[1];

  // a screenshot that is not blank
  const fs::path shot = dir / "shot.png";
  const ExitStatus s =
      chromium(exe, dir / "profile",
               {"--screenshot=" + shot.string(), "--window-size=1200,1600", "--hide-scrollbars"},
               url, dir / "shot.out", dir / "chromium.err");
  ASSERT_TRUE(s.exited && s.code == 0) << s.describe(kChromiumTimeout_s) << '\n'
                                       << fileTail((dir / "chromium.err").string());
  int width = 0, height = 0;
  const double share = nonBackgroundShare(shot, width, height);
  EXPECT_EQ(width, 1200);
  EXPECT_GT(share, 0.02) << "the screenshot is (nearly) blank: " << shot;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace rh1
