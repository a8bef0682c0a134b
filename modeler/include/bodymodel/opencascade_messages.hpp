#pragma once
// OpenCASCADE's translators (STEP, IGES) print transfer statistics to stdout through the
// default messenger. A library must not write to its caller's terminal, so every bodymodel
// entry point that runs a translator calls this first.
namespace bodymodel {

// Removes the standard-output printers from OpenCASCADE's default messenger, once per
// process; safe to call from several threads.
void silenceOpenCascadeMessages();

}  // namespace bodymodel
