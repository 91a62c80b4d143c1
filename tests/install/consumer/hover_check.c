/*
 * hover_check.c - an integrator's program on the installed LCAC library:
 * reads the installed craft file, finds the hover trim on flat ground at
 * the fans' design speed, and checks it against what the physics says
 * before printing it.
 *   hover_check [DATA_DIR]   (default: the CMake package's lcac_DATA_DIR)
 * Exit 0 when every check holds, 1 otherwise.
 */
#include <math.h>
#include <stdio.h>

#include <lcac/config.h>
#include <lcac/trim.h>
#include <lcac/weight.h>

#ifndef LCAC_INSTALLED_DATA_DIR
#define LCAC_INSTALLED_DATA_DIR ""
#endif

static double flat_ground_ft(const void *ctx, double north_ft, double east_ft)
{
    (void)ctx, (void)north_ft, (void)east_ft;
    return 0.0;
}

/* 0 when the trim is the hover the physics allows, else 1 with a line. */
static int check_hover(const lcac_craft_params *craft, const lcac_trim_result *t)
{
    double roll, pitch, yaw;
    lcac_state_euler(&t->state, &roll, &pitch, &yaw);
    /* air runs from the fans into the bag, from the bag into the cushions
     * and out under the skirt: each pressure below the one feeding it */
    for (int i = 0; i < 3; i++)
        if (!(t->p_psf[i] > 0.0 && t->p_psf[i] < t->p_bag_psf)) {
            fprintf(stderr, "cushion %d at %.2f psf, not between 0 and the bag's %.2f\n", i,
                    t->p_psf[i], t->p_bag_psf);
            return 1;
        }
    if (!(t->p_bag_psf < craft->fan_shutoff_pressure_psf)) {
        fprintf(stderr, "bag at %.2f psf, not below the fans' shut-off %.2f\n", t->p_bag_psf,
                craft->fan_shutoff_pressure_psf);
        return 1;
    }
    /* the craft is symmetric port to starboard: no roll on flat ground */
    if (fabs(roll) > 1e-6) {
        fprintf(stderr, "roll %.3g rad on flat ground\n", roll);
        return 1;
    }
    return 0;
}

int main(int argc, char **argv)
{
    const char *data_dir = argc > 1 ? argv[1] : LCAC_INSTALLED_DATA_DIR;
    char path[4096], err[512];
    lcac_craft_params craft;
    lcac_mass_props mass;
    const double no_shift_ft[3] = {0.0, 0.0, 0.0};

    snprintf(path, sizeof path, "%s/craft/lcac.yaml", data_dir);
    if (lcac_config_load_craft(path, &craft, err, sizeof err) != 0) {
        fprintf(stderr, "hover_check: %s\n", err);
        return 1;
    }
    if (lcac_mass_props_from_weight(&craft, 300000.0, no_shift_ft, &mass) != 0) {
        fprintf(stderr, "hover_check: no mass properties for 300,000 lb\n");
        return 1;
    }
    lcac_trim_request req = {.craft = &craft, .mass = mass,
                             .fan_speed_rpm = craft.fan_design_speed_rpm,
                             .terrain_alt = flat_ground_ft};
    lcac_trim_result trim;
    if (lcac_trim_hover(&req, &trim) != 0) {
        fprintf(stderr, "hover_check: no hover trim\n");
        return 1;
    }
    if (check_hover(&craft, &trim) != 0)
        return 1;
    printf("hover at 300000 lb: CG %.3f ft up, cushions %.2f %.2f %.2f psf, bag %.2f psf\n",
           -trim.state.pos_ned_ft[2], trim.p_psf[0], trim.p_psf[1], trim.p_psf[2],
           trim.p_bag_psf);
    return 0;
}
