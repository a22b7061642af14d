// `rgeso-tune dob CONFIG`: Kim and Son's low-order harmonic disturbance observer for the
// state-space plant of the config (docs/dob.md): the design (13)-(17), the orders of
// Remark 3, the b / b_hat interval of (28), and, when the config gives them, the loop
// with the nominal control (37) (poles, margins at the plant input, G_d^y) and the
// simulation of Section 4.2.3. Exit status: 0 when the design exists and every analysed
// or simulated loop of the proposed DOB is stable; 1 when such a loop is unstable; 2 bad
// input (also when no low-order DOB of this form exists for the plant); 3 numerical
// failure.
#include "app.h"
#include "commands.h"
#include "io/commands.h"
#include "io/dob_config.h"

namespace rgeso::app {

namespace {

int run_dob(const CommonOptions& o) {
  return emit_output(o, io::dob_output(io::parse_dob_config(read_config_text(o.config_path)), o.config_path));
}

}  // namespace

Command dob_command() {
  return simple_command("dob", "Kim and Son's low-order harmonic DOB (state-space plant)", &run_dob);
}

}  // namespace rgeso::app
