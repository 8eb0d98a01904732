#include "render/osmesa_context.hpp"

#include <GL/gl.h>
#include <GL/osmesa.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace render {
namespace {

using ::testing::HasSubstr;

TEST(OsmesaContextTest, IsCurrentOnTheCreatingThreadAndAnswersGlCalls) {
  OsmesaContext context(64, 48);
  EXPECT_TRUE(context.isCurrent());
  const char* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  ASSERT_NE(version, nullptr);
  EXPECT_GT(std::string(version).size(), 0u);
}

TEST(OsmesaContextTest, MakeCurrentSwitchesBetweenContexts) {
  OsmesaContext first(32, 32);
  OsmesaContext second(32, 32);
  EXPECT_TRUE(second.isCurrent());
  EXPECT_FALSE(first.isCurrent());
  first.makeCurrent();
  EXPECT_TRUE(first.isCurrent());
  EXPECT_FALSE(second.isCurrent());
}

TEST(OsmesaContextTest, DestroyingTheCurrentContextLeavesNoneCurrent) {
  { OsmesaContext context(16, 16); }
  EXPECT_EQ(OSMesaGetCurrentContext(), nullptr);
}

TEST(OsmesaContextTest, RejectsBadSizes) {
  try {
    OsmesaContext context(0, 10);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& error) {
    EXPECT_THAT(error.what(), HasSubstr("0x10"));
  }
  EXPECT_THROW(OsmesaContext(10, -1), std::invalid_argument);
  EXPECT_THROW(OsmesaContext(100000, 10), std::invalid_argument);
}

}  // namespace
}  // namespace render
