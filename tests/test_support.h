// Small helpers shared by several test files.
#pragma once

#include <cmath>
#include <functional>
#include <numbers>
#include <string>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "core/input_error.h"
#include "lpv/lpv_reference.h"

namespace lpv::test {

// Runs `action`, expects an InputError, and returns its message (empty if none was thrown).
template <typename Action>
std::string errorOf(Action&& action) {
    try {
        action();
    } catch (const lpv::InputError& e) {
        return e.what();
    }
    ADD_FAILURE() << "expected lpv::InputError";
    return {};
}

// Midpoint rule over the sphere in (t = cos theta, phi) with the polar axis +Z; dOmega = dt dphi.
inline double integrateSphere(const std::function<double(glm::vec3)>& f, int tSteps = 1000, int phiSteps = 400) {
    const double pi = std::numbers::pi;
    double sum = 0.0;
    for (int i = 0; i < tSteps; ++i) {
        double t = -1.0 + (i + 0.5) * 2.0 / tSteps;
        double s = std::sqrt(1.0 - t * t);
        for (int j = 0; j < phiSteps; ++j) {
            double phi = (j + 0.5) * 2.0 * pi / phiSteps;
            sum += f(glm::vec3(float(s * std::cos(phi)), float(s * std::sin(phi)), float(t)));
        }
    }
    return sum * (2.0 / tSteps) * (2.0 * pi / phiSteps);
}

// An LPV grid of size^3 cells of cellSize metres with its min corner at origin.
inline lpv::GridPlacement placement(int size, float cellSize = 1.0f, glm::vec3 origin = glm::vec3(0.0f)) {
    lpv::GridPlacement p;
    p.origin = origin;
    p.cellSize = cellSize;
    p.size = size;
    return p;
}

}  // namespace lpv::test
