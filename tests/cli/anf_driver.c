/* Test driver for the generated ANF (tests/cli/export_cli_test.cpp), C99.
 *   anf_driver anf_vectors.csv -> per row, the N estimates (%.17g) after anf_step on
 *                                 the row's v, from anf_init */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "anf.h"

int main(int argc, char** argv) {
  static rgeso_anf ctx;
  FILE* f;
  char line[8192];
  if (argc != 2 || !(f = fopen(argv[1], "r"))) return 2;
  if (!fgets(line, sizeof line, f)) return 2; /* header */
  rgeso_anf_init(&ctx);
  while (fgets(line, sizeof line, f)) {
    char* p = strchr(line, ',');
    rgeso_anf_real omega[RGESO_ANF_N];
    int i;
    if (!p) return 2;
    rgeso_anf_step(&ctx, (rgeso_anf_real)strtod(p + 1, NULL), omega);
    for (i = 0; i < RGESO_ANF_N; ++i) printf(i ? " %.17g" : "%.17g", (double)omega[i]);
    printf("\n");
  }
  fclose(f);
  return 0;
}
