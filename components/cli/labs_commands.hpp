#pragma once
/// @file
/// The labs part of `ethoarena launch` (docs/labs.md): `--lab NAME` starts only that lab's
/// components on the lab's Cyclone configuration (unicast peers, DDS Security when the file says
/// `security: true`) and waits for the other labs' components to be heard; `--check` on a file
/// with labs also checks every lab's certificates and prints the ports each lab must open.

#include <chrono>
#include <string>

#include "cli_context.hpp"
#include "ethoarena/launch/launch_file.hpp"

namespace ethoarena::cli {

/// The whole deployment's check (after parsing): each lab's components, address, ports for the
/// spec's domain and, with security, its certificate and signed documents. Throws Error
/// (kValidation, exit 65) naming every problem.
void check_deployment(const launch::LaunchSpec& spec, const Context& context);

/// The spec `ethoarena launch FILE --lab NAME` runs (launch::lab_launch with the lab's
/// `<Security>` fragment when the deployment is secured).
[[nodiscard]] launch::LaunchSpec lab_spec(const launch::LaunchSpec& spec, const std::string& lab);

/// Runs one lab's launch: starts its components, logs each other lab as its components are heard
/// ("launch: lab 'brain' is here: dog_brain"), every `remind` the ones still missing, and then
/// supervises to the end like `ethoarena launch`. Returns the launch's exit code.
int run_lab_launch(const launch::LaunchSpec& whole, const std::string& lab, const Context& context,
                   std::chrono::seconds remind = std::chrono::seconds(10));

}  // namespace ethoarena::cli
