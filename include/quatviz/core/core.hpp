#pragma once
/// @file
/// Everything of quatviz::core in one include.

#include "quatviz/core/batch.hpp"
#include "quatviz/core/compiled_curve.hpp"
#include "quatviz/core/double_cover.hpp"
#include "quatviz/core/error.hpp"
#include "quatviz/core/exp_log.hpp"
#include "quatviz/core/frames.hpp"
#include "quatviz/core/interpolators.hpp"
#include "quatviz/core/mat3.hpp"
#include "quatviz/core/min_accel.hpp"
#include "quatviz/core/projection.hpp"
#include "quatviz/core/pyramid.hpp"
#include "quatviz/core/quat_curve.hpp"
#include "quatviz/core/quat_curve_stream.hpp"
#include "quatviz/core/quat_surface.hpp"
#include "quatviz/core/quat.hpp"
#include "quatviz/core/rotation.hpp"
#include "quatviz/core/space_curve.hpp"
#include "quatviz/core/sphere.hpp"
#include "quatviz/core/spline.hpp"
#include "quatviz/core/vec.hpp"
