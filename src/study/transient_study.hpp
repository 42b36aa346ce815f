// The loader's part for [[runup]] and [drop] (study.cpp calls it after [simulation] and the controllers).
#pragma once

#include "study/study.hpp"
#include "study/toml_reader.hpp"

namespace whirl {

void read_runups(const toml_reader::Section& top, Study& study);
void read_drop(const toml_reader::Section& top, Study& study);

}  // namespace whirl
