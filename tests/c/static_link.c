/* Links libripe.a, not the shared library: the archive holds meshoptimizer's C++ objects, so a
 * C program needs -lstdc++ (and -lm -lpthread -ldl), as ripe.h and the README say. Generating
 * one mesh pulls the decimation (C++) code in. Prints one line and exits 0 on success. */
#include <stdio.h>
#include <string.h>
#include "ripe.h"

int main(void) {
    const char *id = "granny_smith";
    RipePreset preset;
    RipeMesh mesh;
    size_t vertices = 0;
    if (ripe_preset_load_builtin(id, strlen(id), &preset) != RIPE_STATUS_OK) return 1;
    if (ripe_mesh_generate(preset, 1, 0.5f, 2, &mesh) != RIPE_STATUS_OK) return 2;
    if (ripe_mesh_vertex_count(mesh, &vertices) != RIPE_STATUS_OK || vertices == 0) return 3;
    ripe_mesh_free(mesh);
    ripe_preset_free(preset);
    printf("static link: %zu vertices\n", vertices);
    return 0;
}
