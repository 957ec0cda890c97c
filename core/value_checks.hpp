#pragma once
// The checks every resolution step runs on a scene's numbers, one wording for all: InputError with the
// scene file's dotted key, the rule and the value given.
#include <string>

#include "core/scene.hpp"

namespace packbed {

// Every number of a scene is finite: an infinite height or size would reach the output as "inf".
void require_finite(const std::string& key, double value, const char* unit);
void require_positive(const std::string& key, double value, const char* unit = " m");
void require_non_negative(const std::string& key, double value, const char* unit = " m");

// A contact law: friction finite and not negative, restitution in (0, 1].
void check_contact_law(const std::string& key, const ContactLaw& law);

}  // namespace packbed
