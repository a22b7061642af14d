/* Test driver for the generated controller (tests/cli/export_cli_test.cpp), C99.
 *   driver run test_vectors.csv   -> one "u f_hat" per vector row (%.17g), the
 *                                     controller re-initialised at each signal's k = 0
 *   driver section I W N          -> section I alone on x = sin(W k T), k = 0..N-1
 *   driver retune I W             -> section I's b0 b1 b2 a1 a2 and dR det after
 *                                     set_frequency(I, W) (%.17g), or "rejected"; in the
 *                                     delta form g0 d1 d2 e1 e2 and dR det; then the
 *                                     predictor's taps p[0..PREDICTOR_TAPS-1] */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "controller.h"

int main(int argc, char** argv) {
  static rgeso_controller ctx;
  if (argc == 3 && strcmp(argv[1], "run") == 0) {
    FILE* f = fopen(argv[2], "r");
    char line[4096];
    if (!f) return 2;
    if (!fgets(line, sizeof line, f)) return 2; /* header */
    while (fgets(line, sizeof line, f)) {
      char* p = strchr(line, ',');
      long k;
      rgeso_real r, y[RGESO_Q];
      int j;
      if (!p) return 2;
      k = strtol(p + 1, &p, 10);
      r = (rgeso_real)strtod(p + 1, &p);
      for (j = 0; j < RGESO_Q; ++j) y[j] = (rgeso_real)strtod(p + 1, &p);
      if (k == 0) rgeso_controller_init(&ctx);
      {
        const double u = (double)rgeso_controller_step(&ctx, r, y);
        printf("%.17g %.17g\n", u, (double)rgeso_controller_f_hat(&ctx));
      }
    }
    fclose(f);
    return 0;
  }
  if (argc == 4 && strcmp(argv[1], "retune") == 0) {
    const int i = atoi(argv[2]);
    const double w = strtod(argv[3], NULL);
    rgeso_controller_init(&ctx);
    if (rgeso_controller_set_frequency(&ctx, i, w) != 0) {
      printf("rejected\n");
      return 0;
    }
#if RGESO_SECTION_FORM_DELTA
    printf("%.17g %.17g %.17g %.17g %.17g %.17g %.17g\n", (double)ctx.section[i].g0, (double)ctx.section[i].d1,
           (double)ctx.section[i].d2, (double)ctx.section[i].e1, (double)ctx.section[i].e2, (double)ctx.dR,
           (double)ctx.det);
#else
    printf("%.17g %.17g %.17g %.17g %.17g %.17g %.17g\n", (double)ctx.section[i].b0, (double)ctx.section[i].b1,
           (double)ctx.section[i].b2, (double)ctx.section[i].a1, (double)ctx.section[i].a2, (double)ctx.dR,
           (double)ctx.det);
#endif
    {
      int j;
      for (j = 0; j < RGESO_PREDICTOR_TAPS; ++j) printf("%.17g\n", (double)ctx.p[j]);
    }
    return 0;
  }
  if (argc == 5 && strcmp(argv[1], "section") == 0) {
    const int i = atoi(argv[2]);
    const double w = strtod(argv[3], NULL);
    const long n = strtol(argv[4], NULL, 10);
    long k;
    rgeso_controller_init(&ctx);
    for (k = 0; k < n; ++k)
      printf("%.17g\n", (double)rgeso_controller_section_step(&ctx, i, (rgeso_real)sin(w * (double)k * RGESO_SAMPLE_TIME)));
    return 0;
  }
  return 2;
}
