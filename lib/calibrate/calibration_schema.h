// The declared keys of a calibration file (`stalk calibrate`); docs/specimen-format.md
// ("Calibration files") is generated from them.
#pragma once

#include "config/schema.h"

namespace stalk::calibrate {

const config::Schema& calibration_schema();

}  // namespace stalk::calibrate
