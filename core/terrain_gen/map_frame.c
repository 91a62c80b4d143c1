/*
 * map_frame.c - a terrain map's window and layout (map_frame.h).
 */
#include "map_frame.h"

#include <math.h>

/* 1, 2 or 5 times a power of ten, rounded up (up != 0) or down. */
static double nice(double x, int up)
{
    if (!(x > 0.0) || !isfinite(x))
        return 1.0;
    const double decade = pow(10.0, floor(log10(x)));
    static const double steps[] = {1.0, 2.0, 5.0, 10.0};
    double pick = up ? 10.0 : 1.0;
    for (int k = 0; k < 4; k++) {
        const double s = steps[k] * decade;
        /* a relative tolerance, so that 0.3 * 10 is taken as 3 */
        if (up && s >= x * (1.0 - 1e-9)) {
            pick = steps[k];
            break;
        }
        if (!up && s <= x * (1.0 + 1e-9))
            pick = steps[k];
    }
    return pick * decade;
}

double lcac_map_nice_up(double x)
{
    return nice(x, 1);
}

double lcac_map_nice_down(double x)
{
    return nice(x, 0);
}

/* [lo, hi] widened about its middle to at least span. */
static void widen(double *lo, double *hi, double span)
{
    if (*hi - *lo >= span)
        return;
    const double mid = 0.5 * (*lo + *hi);
    *lo = mid - 0.5 * span;
    *hi = mid + 0.5 * span;
}

void lcac_map_frame_around(const lcac_ne_box *box, double margin_ft, lcac_map_frame *m)
{
    lcac_ne_box w = {box->south_ft - margin_ft, box->north_ft + margin_ft,
                     box->west_ft - margin_ft, box->east_ft + margin_ft};
    /* a window of no size (one point, no margin) still shows a cell */
    widen(&w.south_ft, &w.north_ft, LCAC_TERRAIN_CELL_FT);
    widen(&w.west_ft, &w.east_ft, LCAC_TERRAIN_CELL_FT);
    const double span_n = w.north_ft - w.south_ft, span_e = w.east_ft - w.west_ft;
    widen(&w.south_ft, &w.north_ft, span_e / LCAC_MAP_MAX_ASPECT);
    widen(&w.west_ft, &w.east_ft, span_n / LCAC_MAP_MAX_ASPECT);
    const double e = w.east_ft - w.west_ft, n = w.north_ft - w.south_ft;
    m->ft_per_px = fmax(e / LCAC_MAP_MAX_PLOT_W_PX, n / LCAC_MAP_MAX_PLOT_H_PX);
    m->plot_w_px = (int)ceil(e / m->ft_per_px - 1e-6);
    m->plot_h_px = (int)ceil(n / m->ft_per_px - 1e-6);
    /* whole pixels: the window grows by under a pixel so the scale is exact */
    widen(&w.west_ft, &w.east_ft, m->plot_w_px * m->ft_per_px);
    widen(&w.south_ft, &w.north_ft, m->plot_h_px * m->ft_per_px);
    m->window = w;
    m->canvas_w_px = LCAC_MAP_LEFT_PX + m->plot_w_px + LCAC_MAP_COLORBOX_PX + LCAC_MAP_KEY_PX;
    m->canvas_h_px = LCAC_MAP_TOP_PX + m->plot_h_px + LCAC_MAP_BOTTOM_PX;
    m->east_tic_ft = lcac_map_nice_up(LCAC_MAP_EAST_TIC_PX * m->ft_per_px);
    m->north_tic_ft = lcac_map_nice_up(LCAC_MAP_NORTH_TIC_PX * m->ft_per_px);
    m->scale_bar_ft = lcac_map_nice_down(0.25 * m->plot_w_px * m->ft_per_px);
}
