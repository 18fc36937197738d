#include "ik/urdf_internal.h"

#include <mutex>

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

namespace srsplan::internal {
namespace {

// Collects urdfdom's console_bridge messages so they can go into the error we throw.
class CapturingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) {
      if (!messages.empty()) messages += "; ";
      messages += text;
    }
  }
  std::string messages;
};

}  // namespace

urdf::ModelInterfaceSharedPtr ParseUrdf(const std::string& xml, std::string* messages) {
  // console_bridge's handler is process-global: serialise the swap.
  static std::mutex mutex;
  std::lock_guard<std::mutex> lock(mutex);
  CapturingHandler handler;
  struct Restore {  // put the previous handler back even if urdfdom throws
    Restore(console_bridge::OutputHandler* h) { console_bridge::useOutputHandler(h); }
    ~Restore() { console_bridge::restorePreviousOutputHandler(); }
  };
  urdf::ModelInterfaceSharedPtr model;
  {
    const Restore restore(&handler);
    model = urdf::parseURDF(xml);
  }
  *messages = handler.messages;
  return model;
}

Eigen::Isometry3d ToIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  X.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return X;
}

}  // namespace srsplan::internal
