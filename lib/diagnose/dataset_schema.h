// The declared keys of a dataset's files (dataset.yaml, and metadata.yaml per load case) and of
// a diagnosis file (`stalk diagnose`); docs/specimen-format.md is generated from them.
#pragma once

#include "config/schema.h"

namespace stalk::diagnose {

const config::Schema& dataset_schema();
const config::Schema& metadata_schema();
const config::Schema& diagnosis_schema();

}  // namespace stalk::diagnose
