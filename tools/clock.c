/* The effective clock of this core: 1e9 iterations of a loop whose only dependency chain is one
 * add per iteration (1 cycle on any x86-64 of the last decade), timed by the wall clock. On the
 * project's shared virtual machine it read 0.95-1.48 GHz in one afternoon (2026-12-16), as the
 * benchmarks' absolute timings drifted with it: print it next to them.
 *
 *   gcc -O2 tools/clock.c -o /tmp/clock && /tmp/clock
 */
#include <stdio.h>
#include <time.h>

int main(void) {
    const long n = 1000000000L;
    unsigned long x = 1;
    struct timespec a, b;
    clock_gettime(CLOCK_MONOTONIC, &a);
    for (long i = 0; i < n; i++) {
        __asm__ volatile("add $1, %0" : "+r"(x));
    }
    clock_gettime(CLOCK_MONOTONIC, &b);
    double seconds = (double)(b.tv_sec - a.tv_sec) + (double)(b.tv_nsec - a.tv_nsec) * 1e-9;
    printf("%.3f ns per iteration: an effective %.2f GHz (x = %lu)\n", seconds / n * 1e9, n / seconds / 1e9, x);
    return 0;
}
