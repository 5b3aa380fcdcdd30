#pragma once
// marops's unit texts ("N", "m/s2", "kg.m2", "N.m/(rad.s)", "rpm", "1") as SSP 1.0 units (ssc:Unit with its
// ssc:BaseUnit): the SI exponents of kg m s A K mol cd rad and the factor to SI. The SSP writer declares with them the
// units of the connectors it writes in ssd:Units.
#include <optional>
#include <string>

#include "ssp_model.hpp"

namespace marops::config::ssp {

// The unit a text spells: symbols (the SI base units, rad, and N, J, W, Pa, Hz, V, rpm, deg) with integer exponents
// written after them ("m2", "s-1"), joined by '.' (product) and '/' (quotient; "a/(b.c)" divides by the group), or
// "1" (dimensionless). nullopt for a text it cannot read (or an empty one): the writer then declares no such unit.
std::optional<Unit> unit_from_text(const std::string& text);

}  // namespace marops::config::ssp
