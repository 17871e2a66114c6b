#include <memory>
#include <stdexcept>

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "localizer/ros/localizer_node.h"

namespace localizer
{
// The same wrapper as the node, in a nodelet manager next to the feature extractor.
class LocalizerNodelet : public nodelet::Nodelet
{
private:
  void onInit() override
  {
    try
    {
      node_ = std::make_unique<LocalizerNode>(getMTNodeHandle(), getMTPrivateNodeHandle());
    }
    catch (const std::invalid_argument& e)
    {
      NODELET_FATAL("%s", e.what());
      throw;
    }
  }

  std::unique_ptr<LocalizerNode> node_;
};

}  // namespace localizer

PLUGINLIB_EXPORT_CLASS(localizer::LocalizerNodelet, nodelet::Nodelet)
