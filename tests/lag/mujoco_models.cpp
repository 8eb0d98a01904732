#include "tests/lag/mujoco_models.hpp"

#include <tinyxml2.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <stdexcept>

#include <Eigen/Geometry>

#include "app/world/world_builder.hpp"

namespace rh1::testing {

constexpr double kPi = 3.14159265358979323846;

std::string rh1ModelPath() {
  return std::string(RH1_SOURCE_DIR) + "/mjcf/rh1.xml";
}

ModelPtr loadFloatingRh1() {
  return loadModelFile(rh1ModelPath());
}

ModelPtr loadFixedBaseRh1() {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(rh1ModelPath().c_str()) != tinyxml2::XML_SUCCESS)
    throw std::runtime_error("cannot read " + rh1ModelPath());
  tinyxml2::XMLElement* root = doc.RootElement();
  tinyxml2::XMLElement* pelvis = root->FirstChildElement("worldbody")->FirstChildElement("body");
  pelvis->DeleteChild(pelvis->FirstChildElement("freejoint"));
  root->DeleteChild(root->FirstChildElement("keyframe"));
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  const std::string xml = printer.CStr();

  // mjVFS is large: keep it off the stack
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "rh1_fixed_base.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0)
    throw std::runtime_error("cannot create the in-memory MJCF file");
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), name)], xml.data(), xml.size());
  char error[1024] = "";
  mjModel* m = mj_loadXML(name, vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (!m)
    throw std::runtime_error(std::string("MuJoCo cannot compile the fixed-base Rh-1: ") + error);
  return ModelPtr(m);
}

lag::Configuration randomConfiguration(const lag::KinematicTree& tree, std::mt19937& rng,
                                       double margin_rad) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  lag::Configuration c;
  c.X_WB.setIdentity();
  c.X_WB.translation() = Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
  c.X_WB.linear() = Eigen::Quaterniond(unit(rng), unit(rng), unit(rng), unit(rng))
                        .normalized()
                        .toRotationMatrix();
  c.q.resize(tree.numJoints());
  for (int j = 0; j < tree.numJoints(); ++j) {
    const lag::RevoluteJoint& J = tree.joint(j);
    const double lo = std::isfinite(J.range_lo) ? J.range_lo - margin_rad : -kPi;
    const double hi = std::isfinite(J.range_hi) ? J.range_hi + margin_rad : kPi;
    c.q[j] = std::uniform_real_distribution<double>(lo, hi)(rng);
  }
  return c;
}

Eigen::VectorXd randomVector(int n, double scale, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-scale, scale);
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = unit(rng);
  return v;
}

double relativeError(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

}  // namespace rh1::testing
