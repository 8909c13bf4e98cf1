/* FFT order amplitudes through kiss_fftr (float). */
#include "util/orders.h"
#include "util/mem.h"

#include <kiss_fftr.h>
#include <math.h>
#include <stdlib.h>

int br_orders(const double *x, int n, const int *bins, int nb, double *amp)
{
    if (n < 4 || n % 2) return -1;
    size_t len = 0;
    kiss_fftr_alloc(n, 0, NULL, &len); /* the plan's size, then the plan in our checked block */
    void *plan = br_malloc(len, 1, "the FFT plan");
    kiss_fftr_cfg cfg = kiss_fftr_alloc(n, 0, plan, &len);
    kiss_fft_scalar *in = br_malloc((size_t)n, sizeof *in, "the FFT input");
    kiss_fft_cpx *out = br_malloc((size_t)n / 2 + 1, sizeof *out, "the FFT output");
    int rc = -1;
    if (cfg) { /* NULL only if the plan's size query and the plan disagreed */
        double mean = 0;
        for (int i = 0; i < n; i++) mean += x[i] / n;
        double scale = 0; /* scale to O(1) so that float keeps its 7 digits */
        for (int i = 0; i < n; i++) scale = fmax(scale, fabs(x[i] - mean));
        if (scale == 0) scale = 1;
        for (int i = 0; i < n; i++) in[i] = (kiss_fft_scalar)((x[i] - mean) / scale);
        kiss_fftr(cfg, in, out);
        for (int k = 0; k < nb; k++) {
            int b = bins[k];
            amp[k] = b > 0 && b <= n / 2 ? 2.0 * scale * hypot(out[b].r, out[b].i) / n : NAN;
            if (b == n / 2) amp[k] *= 0.5;
        }
        rc = 0;
    }
    free(in);
    free(out);
    free(plan);
    return rc;
}
