// The register-bank mechanism of the peripheral models: the one the core
// MMRs use too, in isa/ (orgsim/register_bank.h, no SystemC), under the
// models' names.
#pragma once

#include "orgsim/register_bank.h"

namespace orgsim::models {
using orgsim::Access;
using orgsim::bus_error_name;
using orgsim::BusError;
using orgsim::Register;
using orgsim::RegisterBank;
using orgsim::RegisterSpec;
}  // namespace orgsim::models
