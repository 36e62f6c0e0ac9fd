#include "glovebridge/model/model_spec.hpp"

namespace glovebridge::model {

const std::array<const char*, kJoints> kJointNames = {
    "thumb_cmc", "thumb_mcp",  "thumb_ip",   "index_mcp",  "index_pip",
    "index_dip", "middle_mcp", "middle_pip", "middle_dip", "ring_mcp",
    "ring_pip",  "ring_dip",   "little_mcp", "little_pip", "little_dip"};

const std::array<const char*, kFingers> kFingerNames = {"thumb", "index", "middle", "ring",
                                                        "little"};

}  // namespace glovebridge::model
