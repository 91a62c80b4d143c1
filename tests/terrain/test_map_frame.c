/*
 * test_map_frame.c - a terrain map's window and layout
 * (core/terrain_gen/map_frame.h), on the shapes that break a naive map: a
 * track 1,227 ft north by 2 ft east, the same lying east, a single point,
 * a square, and a database larger than the plot has pixels.  For each:
 * the window holds the box and the margin, its sides are within the
 * aspect bound, the plot fits its limits, a foot is as many pixels both
 * ways, tic labels are far enough apart not to overlap, and the scale bar
 * is a round length within a quarter of the width.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>

#include <cmocka.h>

#include "map_frame.h"

/* 1, 2 or 5 times a power of ten. */
static int is_round(double x)
{
    const double m = x / pow(10.0, floor(log10(x) + 1e-9));
    return fabs(m - 1.0) < 1e-9 || fabs(m - 2.0) < 1e-9 || fabs(m - 5.0) < 1e-9;
}

static void check_frame(lcac_ne_box box, double margin_ft)
{
    lcac_map_frame m;
    lcac_map_frame_around(&box, margin_ft, &m);
    const lcac_ne_box *w = &m.window;
    assert_true(w->south_ft <= box.south_ft - margin_ft + 1e-9);
    assert_true(w->north_ft >= box.north_ft + margin_ft - 1e-9);
    assert_true(w->west_ft <= box.west_ft - margin_ft + 1e-9);
    assert_true(w->east_ft >= box.east_ft + margin_ft - 1e-9);
    const double e = w->east_ft - w->west_ft, n = w->north_ft - w->south_ft;
    /* the aspect bound, give or take the pixel the rounding adds */
    assert_true(fmax(e, n) / fmin(e, n) <= LCAC_MAP_MAX_ASPECT * 1.01);
    assert_true(m.plot_w_px <= LCAC_MAP_MAX_PLOT_W_PX && m.plot_h_px <= LCAC_MAP_MAX_PLOT_H_PX);
    assert_true(m.plot_w_px >= LCAC_MAP_MAX_PLOT_W_PX / (2 * LCAC_MAP_MAX_ASPECT));
    assert_true(m.plot_h_px >= LCAC_MAP_MAX_PLOT_H_PX / (2 * LCAC_MAP_MAX_ASPECT));
    assert_float_equal(e / m.plot_w_px, m.ft_per_px, 1e-9 * m.ft_per_px);
    assert_float_equal(n / m.plot_h_px, m.ft_per_px, 1e-9 * m.ft_per_px);
    assert_true(m.east_tic_ft / m.ft_per_px >= LCAC_MAP_EAST_TIC_PX);
    assert_true(m.north_tic_ft / m.ft_per_px >= LCAC_MAP_NORTH_TIC_PX);
    /* and not so far apart that an axis has under two labels */
    assert_true(e / m.east_tic_ft >= 2.0 && n / m.north_tic_ft >= 2.0);
    assert_true(is_round(m.east_tic_ft) && is_round(m.north_tic_ft) && is_round(m.scale_bar_ft));
    assert_true(m.scale_bar_ft <= 0.25 * e && m.scale_bar_ft > 0.05 * e);
    assert_int_equal(m.canvas_w_px, LCAC_MAP_LEFT_PX + m.plot_w_px + LCAC_MAP_COLORBOX_PX +
                                        LCAC_MAP_KEY_PX);
    assert_int_equal(m.canvas_h_px, LCAC_MAP_TOP_PX + m.plot_h_px + LCAC_MAP_BOTTOM_PX);
}

static void test_long_thin_tracks(void **st)
{
    (void)st;
    check_frame((lcac_ne_box){75.0, 1302.0, -1.0, 1.0}, 160.0);  /* north */
    check_frame((lcac_ne_box){-1.0, 1.0, 75.0, 1302.0}, 160.0);  /* east */
    check_frame((lcac_ne_box){0.0, 30000.0, 0.0, 10.0}, 160.0);  /* very long */
}

static void test_points_and_squares(void **st)
{
    (void)st;
    check_frame((lcac_ne_box){10.0, 10.0, -20.0, -20.0}, 160.0); /* a hover */
    check_frame((lcac_ne_box){10.0, 10.0, -20.0, -20.0}, 0.0);   /* no margin */
    check_frame((lcac_ne_box){-246.0, 1435.0, -512.5, 512.5}, 0.0); /* the beach */
    check_frame((lcac_ne_box){0.0, 167936.0, 0.0, 167936.0}, 0.0);  /* 4096 cells a side */
}

static void test_nice_numbers(void **st)
{
    (void)st;
    assert_float_equal(lcac_map_nice_up(0.3 * 10.0), 5.0, 1e-12);
    assert_float_equal(lcac_map_nice_up(3.0), 5.0, 1e-12);
    assert_float_equal(lcac_map_nice_up(2.0), 2.0, 1e-12);
    assert_float_equal(lcac_map_nice_up(7.0), 10.0, 1e-12);
    assert_float_equal(lcac_map_nice_up(0.011), 0.02, 1e-12);
    assert_float_equal(lcac_map_nice_down(7.0), 5.0, 1e-12);
    assert_float_equal(lcac_map_nice_down(1999.0), 1000.0, 1e-9);
    assert_float_equal(lcac_map_nice_down(0.3), 0.2, 1e-12);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_long_thin_tracks),
        cmocka_unit_test(test_points_and_squares),
        cmocka_unit_test(test_nice_numbers),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
