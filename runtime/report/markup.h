// Escaping text for XML and HTML (JUnit and the HTML report share it).
#pragma once

#include <string>

namespace crazysim::rt::report {

// Escapes & < > " ' and drops characters XML 1.0 forbids (control codes but tab/newline/CR).
std::string escape_xml(const std::string& text);

// A short fixed-point number: `decimals` places, trailing zeros dropped ("0.25", "3").
std::string short_number(double v, int decimals = 3);

}  // namespace crazysim::rt::report
