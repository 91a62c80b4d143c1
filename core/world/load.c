/*
 * load.c - files named by the user, or the built-in copies (load.h).
 */
#include "load.h"

#include <stdio.h>
#include <string.h>

#include "builtin.h"
#include "lcac/config.h"

int lcac_load_craft(const char *path, lcac_craft_params *out, char *err, size_t err_size)
{
    if (path)
        return lcac_config_load_craft(path, out, err, err_size);
    const lcac_builtin_file *f = lcac_builtin_find("craft/lcac.yaml");
    return lcac_config_parse_craft("builtin:craft/lcac.yaml", f->text, f->len, out, err,
                                   err_size);
}

int lcac_load_types(const char *path, lcac_terrain_types *out, char *err, size_t err_size)
{
    if (path)
        return lcac_config_load_types(path, out, err, err_size);
    const lcac_builtin_file *f = lcac_builtin_find("terrain/types.yaml");
    return lcac_config_parse_types("builtin:terrain/types.yaml", f->text, f->len, out, err,
                                   err_size);
}

static int is_path(const char *s)
{
    const size_t n = strlen(s);
    return strchr(s, '/') != NULL || (n > 5 && strcmp(s + n - 5, ".yaml") == 0);
}

int lcac_load_scenario(const char *name_or_path, const lcac_terrain_types *types,
                       lcac_scenario *out, char *err, size_t err_size)
{
    if (is_path(name_or_path)) {
        if (lcac_config_load_scenario(name_or_path, types, out, err, err_size) != 0)
            return -1;
        /* databases the scenario names are found beside it */
        const char *slash = strrchr(name_or_path, '/');
        if (slash)
            snprintf(out->base_dir, sizeof out->base_dir, "%.*s", (int)(slash - name_or_path),
                     name_or_path);
        else
            snprintf(out->base_dir, sizeof out->base_dir, ".");
        return 0;
    }
    char key[128], label[160];
    snprintf(key, sizeof key, "scenarios/%s.yaml", name_or_path);
    const lcac_builtin_file *f = lcac_builtin_find(key);
    if (!f) {
        char names[256] = "";
        for (const lcac_builtin_file *b = lcac_builtin_files; b->name; b++) {
            if (strncmp(b->name, "scenarios/", 10) != 0 || !strstr(b->name, ".yaml"))
                continue;
            const size_t used = strlen(names);
            snprintf(names + used, sizeof names - used, "%s%.*s", used ? ", " : "",
                     (int)(strlen(b->name) - 15), b->name + 10);
        }
        snprintf(err, err_size, "no built-in scenario '%s' (built in: %s; or give a .yaml file)",
                 name_or_path, names);
        return -1;
    }
    snprintf(label, sizeof label, "builtin:%s", key);
    return lcac_config_parse_scenario(label, f->text, f->len, types, out, err, err_size);
}

void lcac_list_scenarios(FILE *out, const lcac_terrain_types *types)
{
    for (const lcac_builtin_file *f = lcac_builtin_files; f->name; f++) {
        if (strncmp(f->name, "scenarios/", 10) != 0)
            continue;
        lcac_scenario sc;
        char err[256];
        if (lcac_config_parse_scenario(f->name, f->text, f->len, types, &sc, err, sizeof err) != 0)
            continue;
        fprintf(out, "  %-10s %s\n", sc.name, sc.description);
        lcac_scenario_destroy(&sc);
    }
}
