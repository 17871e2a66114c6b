#ifndef ARDRONE_EKF_CONFIG_YAML_H
#define ARDRONE_EKF_CONFIG_YAML_H

#include <string>
#include <vector>

#include "ardrone_ekf/params.h"

namespace ardrone_ekf
{
// The node's whole configuration, as config/ekf.yaml holds it (one flat mapping of keys).
struct EkfConfig
{
  EkfParams ekf;
  NodeParams node;
};

// Declares every key of config/ekf.yaml (the filter's and the node's) into `schema`, bound to `config`.
void declareConfig(ardrone_common::ParamSchema& schema, EkfConfig& config);

// Parses a YAML mapping into an EkfConfig, starting from the in-class defaults. Throws
// std::invalid_argument (ardrone_common::ParamError) on a parse error, a mistyped or out-of-range key (naming it)
// or a missing required key; keys that are not parameters are appended to unknown_keys (if given). The rules
// that involve several fields are validate()'s.
EkfConfig parseConfigYaml(const std::string& yaml_text, std::vector<std::string>* unknown_keys);

// Same, from a file; throws std::invalid_argument if the file cannot be read.
EkfConfig loadConfigYaml(const std::string& path, std::vector<std::string>* unknown_keys);

}  // namespace ardrone_ekf

#endif  // ARDRONE_EKF_CONFIG_YAML_H
