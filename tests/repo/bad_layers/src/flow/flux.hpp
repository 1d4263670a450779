#pragma once
// flow/ may not know motion/ (DESIGN.md "Layers").
#include "grid/block.hpp"
#include "motion/body.hpp"
