/* Replays fuzz inputs (files named on the command line) through the fuzz
 * target without libFuzzer, so that any compiler with ASan/UBSan can run the
 * regression inputs in tests/c/crashes (not generated). */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int main(int argc, char **argv)
{
    int i;
    for (i = 1; i < argc; ++i) {
        FILE *f = fopen(argv[i], "rb");
        static uint8_t buf[1 << 16];
        size_t k;
        if (!f) { fprintf(stderr, "cannot open %s\n", argv[i]); return 2; }
        k = fread(buf, 1, sizeof buf, f);
        fclose(f);
        LLVMFuzzerTestOneInput(buf, k);
    }
    printf("replayed %d\n", argc - 1);
    return 0;
}
