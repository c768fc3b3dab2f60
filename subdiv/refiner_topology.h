#pragma once
// Internal: conversion of a Cage into OpenSubdiv's topology. A private header
// (not in the installed package, not included by public headers), so
// OpenSubdiv types stay out of the public API.
#include <memory>
#include <string>

#include <opensubdiv/far/topologyRefiner.h>
#include <opensubdiv/sdc/options.h>
#include <opensubdiv/sdc/types.h>

#include "cage/cage.h"

namespace squashpose::subdiv::detail {

namespace Osd = OpenSubdiv::OPENSUBDIV_VERSION;

Osd::Sdc::SchemeType sdcScheme(cage::Scheme scheme);
Osd::Sdc::Options sdcOptions(const cage::Cage& cage);

/// Checks the cage's indices and tags and builds an unrefined TopologyRefiner.
/// Throws InputError with OpenSubdiv's own message when it refuses the mesh.
std::unique_ptr<Osd::Far::TopologyRefiner> makeTopologyRefiner(const cage::Cage& cage);

}  // namespace squashpose::subdiv::detail
