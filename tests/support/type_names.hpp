#pragma once
// Test support: short names of the swimming models for doctest's TEST_CASE_TEMPLATE, so that
// a templated test is registered with ctest as "name<SurgeYaw>", not with the model's full
// template type. Include it (after <doctest/doctest.h>) in every test file whose
// TEST_CASE_TEMPLATE lists models; a model missing here shows up long in `ctest -N`.
#include <doctest/doctest.h>

#include <lumbricus/models/swimming_model.hpp>

TYPE_TO_STRING_AS("Surge", lumbricus::Surge<double>);
TYPE_TO_STRING_AS("Heave", lumbricus::Heave<double>);
TYPE_TO_STRING_AS("SurgeYaw", lumbricus::SurgeYaw<double>);
TYPE_TO_STRING_AS("Planar", lumbricus::Planar<double>);
TYPE_TO_STRING_AS("Vertical", lumbricus::Vertical<double>);
TYPE_TO_STRING_AS("SixDof", lumbricus::SixDof<double>);
TYPE_TO_STRING_AS("QuaternionSixDof", lumbricus::SixDof<double, lumbricus::QuaternionAttitude>);
TYPE_TO_STRING_AS("Surge<float>", lumbricus::Surge<float>);
TYPE_TO_STRING_AS("Heave<float>", lumbricus::Heave<float>);
TYPE_TO_STRING_AS("SurgeYaw<float>", lumbricus::SurgeYaw<float>);
TYPE_TO_STRING_AS("Planar<float>", lumbricus::Planar<float>);
TYPE_TO_STRING_AS("Vertical<float>", lumbricus::Vertical<float>);
TYPE_TO_STRING_AS("SixDof<float>", lumbricus::SixDof<float>);
TYPE_TO_STRING_AS("QuaternionSixDof<float>",
                  lumbricus::SixDof<float, lumbricus::QuaternionAttitude>);
