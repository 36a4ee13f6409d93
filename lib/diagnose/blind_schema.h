// The declared keys of a blind-test file (`stalk blind-test`); docs/specimen-format.md is
// generated from them.
#pragma once

#include "config/schema.h"

namespace stalk::diagnose {

const config::Schema& blind_test_schema();

}  // namespace stalk::diagnose
