#include "core/value_checks.hpp"

#include <cmath>

#include "core/input_error.hpp"
#include "core/number_text.hpp"

namespace packbed {

void require_finite(const std::string& key, double value, const char* unit) {
  if (!std::isfinite(value)) throw InputError(key, "must be a finite number (got " + number_text(value) + unit + ")");
}

void require_positive(const std::string& key, double value, const char* unit) {
  require_finite(key, value, unit);
  if (!(value > 0)) throw InputError(key, "must be positive (got " + number_text(value) + unit + ")");
}

void require_non_negative(const std::string& key, double value, const char* unit) {
  require_finite(key, value, unit);
  if (!(value >= 0)) throw InputError(key, "must not be negative (got " + number_text(value) + unit + ")");
}

void check_contact_law(const std::string& key, const ContactLaw& law) {
  require_finite(key + ".friction", law.friction, "");
  if (!(law.friction >= 0))
    throw InputError(key + ".friction", "must not be negative (got " + number_text(law.friction) + ")");
  if (!(law.restitution > 0 && law.restitution <= 1))
    throw InputError(key + ".restitution", "must lie in (0, 1] (got " + number_text(law.restitution) + ")");
}

}  // namespace packbed
