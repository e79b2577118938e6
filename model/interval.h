// Interval<F>, the tolerance model (docs/tolerance.md): the values a device meeting the Vulkan
// precision requirements may produce for an expression in format F. Callers include this header:
// the type and its arithmetic (interval/interval.h), the transcendental words
// (interval/transcendental.h) and the vector words (interval/vector.h). Its lanes form, several
// vectors at a time, is model/lanes/ (CONTRIBUTING.md: the interval model is written twice).
#pragma once
#include "model/interval/interval.h"
#include "model/interval/transcendental.h"
#include "model/interval/vector.h"
