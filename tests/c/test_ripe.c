/*
 * C tests of the ripe C ABI: every exported function with good and bad input (NULL pointers,
 * short buffers, freed handles, double frees, NaN, malformed JSON, wrong sizes), run by
 * tests/c/run.sh under Valgrind. The header is included twice on purpose (include guard).
 * The last line printed is "N passed, N failed".
 */
#include "ripe.h"
#include "ripe.h"

#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef RIPE_EXPECTED_VERSION
#error "compile with -DRIPE_EXPECTED_VERSION=\"x.y.z\" (the version in Cargo.toml)"
#endif

static int passed = 0;
static int failed = 0;

static void check(int ok, const char *what, int line) {
    if (ok) {
        passed++;
    } else {
        failed++;
        fprintf(stderr, "FAIL line %d: %s\n", line, what);
    }
}
#define CHECK(cond) check((cond) ? 1 : 0, #cond, __LINE__)

static void expect(RipeStatus got, RipeStatus want, const char *what, int line) {
    if (got == want) {
        passed++;
        return;
    }
    char msg[512];
    size_t n = 0;
    msg[0] = 0;
    ripe_last_error_message(msg, sizeof msg, &n);
    failed++;
    fprintf(stderr, "FAIL line %d: %s: got %d (%s), want %d (%s); last error: %s\n", line, what,
            (int)got, ripe_status_message((uint32_t)got), (int)want,
            ripe_status_message((uint32_t)want), msg);
}
#define EXPECT(call, want) expect((call), (want), #call, __LINE__)

/* The last error message, copied count-then-fill into a malloc'ed string (caller frees). */
static char *last_error(void) {
    size_t need = 0;
    if (ripe_last_error_message(NULL, 0, &need) != RIPE_STATUS_OK) return NULL;
    char *buf = (char *)malloc(need);
    size_t wrote = 0;
    if (buf == NULL || ripe_last_error_message(buf, need, &wrote) != RIPE_STATUS_OK ||
        wrote != need || buf[need - 1] != 0) {
        free(buf);
        return NULL;
    }
    return buf;
}

static int last_error_contains(const char *word) {
    char *m = last_error();
    int ok = m != NULL && strstr(m, word) != NULL;
    if (!ok) fprintf(stderr, "  last error \"%s\" lacks \"%s\"\n", m ? m : "(none)", word);
    free(m);
    return ok;
}

static void test_versions_and_statuses(void) {
    CHECK(ripe_abi_version() == RIPE_ABI_VERSION);
    /* The layouts Rust and C# agree on (rust/ripe-ffi/src/tests/handles.rs checks the same). */
    CHECK(sizeof(RipePreset) == 8 && sizeof(RipeMesh) == 8);
    CHECK(sizeof(RipeAgeing) == 8 && sizeof(RipeBake) == 8 && sizeof(RipeAgeingPrep) == 8);
    CHECK(sizeof(RipeRect) == 16 && sizeof(RipeAabb) == 24);
    CHECK(sizeof(RipeMeshInfo) == 32 && sizeof(RipeVertexLayout) == 20);
    CHECK(sizeof(RipeAgeingInfo) == 36 && sizeof(RipeStatus) == 4);
    CHECK(strcmp(ripe_version(), RIPE_EXPECTED_VERSION) == 0);
    /* Identity fingerprints: 16 lowercase hex digits each, static, and not the same text. */
    const char *fingerprints[2] = {ripe_output_version(), ripe_preset_format_version()};
    for (int f = 0; f < 2; f++) {
        CHECK(fingerprints[f] != NULL && strlen(fingerprints[f]) == 16);
        for (const char *c = fingerprints[f]; *c; c++)
            CHECK((*c >= '0' && *c <= '9') || (*c >= 'a' && *c <= 'f'));
    }
    CHECK(strcmp(fingerprints[0], fingerprints[1]) != 0);
    CHECK(ripe_output_version() == fingerprints[0]);
    const RipeStatus all[] = {
        RIPE_STATUS_OK, RIPE_STATUS_NULL_POINTER, RIPE_STATUS_INVALID_HANDLE,
        RIPE_STATUS_BUFFER_TOO_SMALL, RIPE_STATUS_INVALID_ARGUMENT, RIPE_STATUS_JSON,
        RIPE_STATUS_INVALID_PRESET, RIPE_STATUS_LIMIT, RIPE_STATUS_UNKNOWN_NAME,
        RIPE_STATUS_GEOMETRY, RIPE_STATUS_CANCELLED, RIPE_STATUS_IO, RIPE_STATUS_BUSY,
        RIPE_STATUS_INDEX_OVERFLOW, RIPE_STATUS_PANIC, RIPE_STATUS_INTERNAL};
    size_t n = sizeof all / sizeof all[0];
    for (size_t i = 0; i < n; i++) {
        CHECK((int)all[i] == (int)i); /* fixed numbers */
        const char *m = ripe_status_message((uint32_t)all[i]);
        CHECK(m != NULL && strlen(m) > 0 && strcmp(m, "unknown status") != 0);
    }
    CHECK(strcmp(ripe_status_message(1000), "unknown status") == 0);
    CHECK(strcmp(ripe_status_message(UINT32_MAX), "unknown status") == 0);
}

static void test_last_error(void) {
    RipePreset p = {0};
    EXPECT(ripe_preset_load_json(NULL, 4, &p), RIPE_STATUS_NULL_POINTER);
    CHECK(last_error_contains("json"));
    size_t need = 0, wrote = 12345;
    EXPECT(ripe_last_error_message(NULL, 0, &need), RIPE_STATUS_OK);
    CHECK(need > 1);
    char small[2] = {'x', 'y'};
    EXPECT(ripe_last_error_message(small, sizeof small, &wrote), RIPE_STATUS_BUFFER_TOO_SMALL);
    CHECK(small[0] == 'x' && small[1] == 'y' && wrote == 12345);
    EXPECT(ripe_last_error_message(small, sizeof small, NULL), RIPE_STATUS_NULL_POINTER);
    EXPECT(ripe_last_error_message(NULL, 8, &wrote), RIPE_STATUS_NULL_POINTER);
    /* A successful call clears it. */
    EXPECT(ripe_preset_free(p), RIPE_STATUS_OK);
    EXPECT(ripe_last_error_message(NULL, 0, &need), RIPE_STATUS_OK);
    CHECK(need == 1);
}

/* Copies a string out with count-then-fill; returns a malloc'ed string or NULL. */
typedef RipeStatus (*PresetStringFn)(RipePreset, char *, size_t, size_t *);
static char *preset_string(PresetStringFn f, RipePreset p) {
    size_t need = 0, wrote = 0;
    if (f(p, NULL, 0, &need) != RIPE_STATUS_OK) return NULL;
    char *buf = (char *)malloc(need);
    if (buf == NULL) return NULL;
    if (f(p, buf, need, &wrote) != RIPE_STATUS_OK || wrote != need) {
        free(buf);
        return NULL;
    }
    return buf;
}

static const char *BAD_JSON[] = {
    "",
    "{",
    "{\"id\": \"x\", \"name\": 3, \"shape\": {}}",
    "[1, 2, 3]",
    "{\"id\": \"Bad Id\", \"name\": \" \", \"shape\": {}}",
    "null",
};

static void test_presets(RipePreset *out_first) {
    size_t count = ripe_preset_builtin_count();
    CHECK(count > 0);
    size_t need = 0;
    EXPECT(ripe_preset_builtin_name(count, NULL, 0, &need), RIPE_STATUS_INVALID_ARGUMENT);
    EXPECT(ripe_preset_builtin_name(0, NULL, 0, NULL), count ? RIPE_STATUS_NULL_POINTER
                                                             : RIPE_STATUS_INVALID_ARGUMENT);
    for (size_t i = 0; i < count; i++) {
        EXPECT(ripe_preset_builtin_name(i, NULL, 0, &need), RIPE_STATUS_OK);
        char *name = (char *)malloc(need);
        size_t wrote = 0;
        CHECK(name != NULL);
        if (name == NULL) return;
        EXPECT(ripe_preset_builtin_name(i, name, need - 1, &wrote), RIPE_STATUS_BUFFER_TOO_SMALL);
        EXPECT(ripe_preset_builtin_name(i, name, need, &wrote), RIPE_STATUS_OK);
        CHECK(wrote == need && strlen(name) == need - 1);
        RipePreset p = {0};
        EXPECT(ripe_preset_load_builtin(name, strlen(name), &p), RIPE_STATUS_OK);
        CHECK(p.id != 0);
        char *id = preset_string(ripe_preset_id, p);
        CHECK(id != NULL && strcmp(id, name) == 0);
        char *hash = preset_string(ripe_preset_content_hash, p);
        CHECK(hash != NULL && strlen(hash) == 64);
        if (i == 0) {
            *out_first = p;
        } else {
            EXPECT(ripe_preset_free(p), RIPE_STATUS_OK);
            EXPECT(ripe_preset_free(p), RIPE_STATUS_OK); /* double free */
            char h[65];
            size_t hn = 0;
            EXPECT(ripe_preset_content_hash(p, h, sizeof h, &hn), RIPE_STATUS_INVALID_HANDLE);
            EXPECT(ripe_preset_id(p, NULL, 0, &hn), RIPE_STATUS_INVALID_HANDLE);
        }
        free(id);
        free(hash);
        free(name);
    }
    RipePreset p = {77};
    EXPECT(ripe_preset_load_builtin("no_such_fruit", 13, &p), RIPE_STATUS_UNKNOWN_NAME);
    CHECK(last_error_contains("no_such_fruit"));
    CHECK(p.id == 77); /* outputs only on success */
    EXPECT(ripe_preset_load_builtin(NULL, 3, &p), RIPE_STATUS_NULL_POINTER);
    EXPECT(ripe_preset_load_builtin("fuji", 4, NULL), RIPE_STATUS_NULL_POINTER);
    EXPECT(ripe_preset_load_builtin("\xff\xfe", 2, &p), RIPE_STATUS_INVALID_ARGUMENT);
    CHECK(last_error_contains("UTF-8"));
    CHECK(p.id == 77);
    EXPECT(ripe_preset_free((RipePreset){0}), RIPE_STATUS_OK);
    EXPECT(ripe_preset_free((RipePreset){0x123456789abcdefULL}), RIPE_STATUS_OK);
    EXPECT(ripe_preset_id((RipePreset){0}, NULL, 0, &need), RIPE_STATUS_INVALID_HANDLE);
}

static void test_preset_json(RipePreset first) {
    /* A built-in's canonical JSON is not exposed: rebuild a valid document from the bad ones
       instead and check every malformed text is rejected with a path-bearing message. */
    size_t n = sizeof BAD_JSON / sizeof BAD_JSON[0];
    for (size_t i = 0; i < n; i++) {
        RipePreset p = {99};
        RipeStatus st = ripe_preset_load_json(BAD_JSON[i], strlen(BAD_JSON[i]), &p);
        CHECK(st == RIPE_STATUS_JSON || st == RIPE_STATUS_INVALID_PRESET);
        CHECK(p.id == 99);
        size_t need = 0;
        RipeStatus verdict = RIPE_STATUS_OK;
        EXPECT(ripe_preset_validate_json(BAD_JSON[i], strlen(BAD_JSON[i]), NULL, 0, &need,
                                         &verdict),
               RIPE_STATUS_OK);
        CHECK(verdict == st);
        char *report = (char *)malloc(need);
        size_t wrote = 0;
        CHECK(report != NULL);
        if (report == NULL) continue;
        EXPECT(ripe_preset_validate_json(BAD_JSON[i], strlen(BAD_JSON[i]), report, need, &wrote,
                                         &verdict),
               RIPE_STATUS_OK);
        CHECK(wrote == need && strlen(report) > 0);
        free(report);
    }
    /* Path in the report of a type error, and every broken rule listed. */
    const char *typed = BAD_JSON[2];
    char rep[1024];
    size_t wrote = 0;
    RipeStatus verdict = RIPE_STATUS_OK;
    EXPECT(ripe_preset_validate_json(typed, strlen(typed), rep, sizeof rep, &wrote, &verdict),
           RIPE_STATUS_OK);
    CHECK(verdict == RIPE_STATUS_JSON && strncmp(rep, "name: ", 6) == 0);
    /* Bad arguments. */
    EXPECT(ripe_preset_validate_json(NULL, 1, rep, sizeof rep, &wrote, &verdict),
           RIPE_STATUS_NULL_POINTER);
    EXPECT(ripe_preset_validate_json(typed, strlen(typed), rep, sizeof rep, NULL, &verdict),
           RIPE_STATUS_NULL_POINTER);
    EXPECT(ripe_preset_validate_json(typed, strlen(typed), rep, sizeof rep, &wrote, NULL),
           RIPE_STATUS_NULL_POINTER);
    EXPECT(ripe_preset_validate_json(typed, strlen(typed), rep, 3, &wrote, &verdict),
           RIPE_STATUS_BUFFER_TOO_SMALL);
    RipePreset p = {0};
    EXPECT(ripe_preset_load_json(typed, strlen(typed), NULL), RIPE_STATUS_NULL_POINTER);
    EXPECT(ripe_preset_load_json("{\"a\":\xff}", 7, &p), RIPE_STATUS_INVALID_ARGUMENT);
    (void)first;
}

static void test_mesh(RipePreset preset) {
    RipeMesh m = {0};
    EXPECT(ripe_mesh_generate(preset, 42, 0.3f, 0, &m), RIPE_STATUS_OK);
    CHECK(m.id != 0);
    size_t nv = 0, ni = 0;
    EXPECT(ripe_mesh_vertex_count(m, &nv), RIPE_STATUS_OK);
    EXPECT(ripe_mesh_index_count(m, &ni), RIPE_STATUS_OK);
    CHECK(nv > 0 && ni > 0 && ni % 3 == 0);
    EXPECT(ripe_mesh_vertex_count(m, NULL), RIPE_STATUS_NULL_POINTER);
    EXPECT(ripe_mesh_index_count(m, NULL), RIPE_STATUS_NULL_POINTER);

    float *pos = (float *)malloc(nv * 3 * sizeof(float));
    float *nor = (float *)malloc(nv * 3 * sizeof(float));
    float *tan = (float *)malloc(nv * 4 * sizeof(float));
    float *uv = (float *)malloc(nv * 2 * sizeof(float));
    uint32_t *i32 = (uint32_t *)malloc(ni * sizeof(uint32_t));
    uint16_t *i16 = (uint16_t *)malloc(ni * sizeof(uint16_t));
    CHECK(pos && nor && tan && uv && i32 && i16);
    if (!(pos && nor && tan && uv && i32 && i16)) return;

    EXPECT(ripe_mesh_copy_positions(m, pos, nv * 3), RIPE_STATUS_OK);
    EXPECT(ripe_mesh_copy_normals(m, nor, nv * 3), RIPE_STATUS_OK);
    EXPECT(ripe_mesh_copy_tangents(m, tan, nv * 4), RIPE_STATUS_OK);
    EXPECT(ripe_mesh_copy_uvs(m, uv, nv * 2), RIPE_STATUS_OK);
    EXPECT(ripe_mesh_copy_indices_u32(m, i32, ni), RIPE_STATUS_OK);
    /* Short buffers and NULL. */
    EXPECT(ripe_mesh_copy_positions(m, pos, nv * 3 - 1), RIPE_STATUS_BUFFER_TOO_SMALL);
    EXPECT(ripe_mesh_copy_normals(m, nor, 0), RIPE_STATUS_BUFFER_TOO_SMALL);
    EXPECT(ripe_mesh_copy_tangents(m, NULL, nv * 4), RIPE_STATUS_NULL_POINTER);
    EXPECT(ripe_mesh_copy_uvs(m, uv, nv), RIPE_STATUS_BUFFER_TOO_SMALL);
    EXPECT(ripe_mesh_copy_indices_u32(m, i32, ni - 1), RIPE_STATUS_BUFFER_TOO_SMALL);
    EXPECT(ripe_mesh_copy_indices_u32(m, NULL, ni), RIPE_STATUS_NULL_POINTER);
    /* Misaligned float pointer. */
    EXPECT(ripe_mesh_copy_positions(m, (float *)((char *)pos + 1), nv * 3 - 1),
           RIPE_STATUS_INVALID_ARGUMENT);

    int sane = 1;
    for (size_t i = 0; i < ni; i++) sane &= i32[i] < nv;
    for (size_t i = 0; i < nv * 3; i++) sane &= isfinite(pos[i]) != 0;
    for (size_t i = 0; i < nv; i++) {
        float l = nor[3 * i] * nor[3 * i] + nor[3 * i + 1] * nor[3 * i + 1] +
                  nor[3 * i + 2] * nor[3 * i + 2];
        sane &= fabsf(l - 1.0f) < 1e-3f;
        sane &= fabsf(fabsf(tan[4 * i + 3]) - 1.0f) < 1e-6f;
        sane &= uv[2 * i] >= 0.0f && uv[2 * i] <= 1.0f;
    }
    CHECK(sane);

    uint8_t fits = 7;
    EXPECT(ripe_mesh_fits_u16(m, &fits), RIPE_STATUS_OK);
    CHECK(fits == (nv <= 65536 ? 1 : 0));
    EXPECT(ripe_mesh_fits_u16(m, NULL), RIPE_STATUS_NULL_POINTER);
    if (fits) {
        EXPECT(ripe_mesh_copy_indices_u16(m, i16, ni), RIPE_STATUS_OK);
        int same = 1;
        for (size_t i = 0; i < ni; i++) same &= i16[i] == i32[i];
        CHECK(same);
    } else {
        EXPECT(ripe_mesh_copy_indices_u16(m, i16, ni), RIPE_STATUS_INDEX_OVERFLOW);
    }
    EXPECT(ripe_mesh_copy_indices_u16(m, i16, ni - 1), RIPE_STATUS_BUFFER_TOO_SMALL);

    /* Interleaved: position, normal, tangent, uv plus 4 spare bytes, as one Unity stream. */
    RipeVertexLayout layout = {52, 0, 12, 24, 40};
    uint8_t *vb = (uint8_t *)malloc(nv * 52);
    CHECK(vb != NULL);
    if (vb != NULL) {
        memset(vb, 0xAB, nv * 52);
        EXPECT(ripe_mesh_copy_interleaved(m, &layout, vb, nv * 52), RIPE_STATUS_OK);
        int same = 1;
        for (size_t v = 0; v < nv; v++) {
            same &= memcmp(vb + v * 52, pos + 3 * v, 12) == 0;
            same &= memcmp(vb + v * 52 + 12, nor + 3 * v, 12) == 0;
            same &= memcmp(vb + v * 52 + 24, tan + 4 * v, 16) == 0;
            same &= memcmp(vb + v * 52 + 40, uv + 2 * v, 8) == 0;
            same &= vb[v * 52 + 48] == 0xAB && vb[v * 52 + 51] == 0xAB;
        }
        CHECK(same);
        EXPECT(ripe_mesh_copy_interleaved(m, &layout, vb, nv * 52 - 1),
               RIPE_STATUS_BUFFER_TOO_SMALL);
        EXPECT(ripe_mesh_copy_interleaved(m, NULL, vb, nv * 52), RIPE_STATUS_NULL_POINTER);
        EXPECT(ripe_mesh_copy_interleaved(m, &layout, NULL, nv * 52), RIPE_STATUS_NULL_POINTER);
        RipeVertexLayout bad[] = {
            {0, 0, -1, -1, -1},    /* stride 0 */
            {12, 4, -1, -1, -1},   /* past the stride */
            {24, 0, 8, -1, -1},    /* overlap */
            {52, 0, 12, -5, 40},   /* offset below -1 */
        };
        for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) {
            EXPECT(ripe_mesh_copy_interleaved(m, &bad[k], vb, nv * 52),
                   RIPE_STATUS_INVALID_ARGUMENT);
        }
        free(vb);
    }

    RipeAabb box;
    EXPECT(ripe_mesh_bounds(m, &box), RIPE_STATUS_OK);
    int inside = 1;
    for (size_t v = 0; v < nv; v++) {
        for (int k = 0; k < 3; k++) {
            inside &= pos[3 * v + k] >= box.min[k] && pos[3 * v + k] <= box.max[k];
        }
    }
    CHECK(inside && box.max[1] > box.min[1]);
    EXPECT(ripe_mesh_bounds(m, NULL), RIPE_STATUS_NULL_POINTER);
    float dev = -1.0f;
    EXPECT(ripe_mesh_deviation(m, &dev), RIPE_STATUS_OK);
    CHECK(isfinite(dev) && dev >= 0.0f);
    EXPECT(ripe_mesh_deviation(m, NULL), RIPE_STATUS_NULL_POINTER);
    RipeMeshInfo info;
    EXPECT(ripe_mesh_info(m, &info), RIPE_STATUS_OK);
    CHECK(info.seed == 42 && info.deformity == 0.3f && info.lod == 0 && info.lod_count >= 1);
    CHECK(info.deviation == dev);
    EXPECT(ripe_mesh_info(m, NULL), RIPE_STATUS_NULL_POINTER);

    /* Parts: index ranges after the skin, in order, inside the index list. */
    size_t np = 0;
    EXPECT(ripe_mesh_part_count(m, &np), RIPE_STATUS_OK);
    EXPECT(ripe_mesh_part_count(m, NULL), RIPE_STATUS_NULL_POINTER);
    if (np == 0) {
        EXPECT(ripe_mesh_copy_parts(m, NULL, 0), RIPE_STATUS_OK);
    } else {
        RipeMeshPart *parts = (RipeMeshPart *)calloc(np, sizeof(RipeMeshPart));
        CHECK(parts != NULL);
        if (parts != NULL) {
            EXPECT(ripe_mesh_copy_parts(m, parts, np - 1), RIPE_STATUS_BUFFER_TOO_SMALL);
            CHECK(parts[0].index_count == 0);
            EXPECT(ripe_mesh_copy_parts(m, NULL, np), RIPE_STATUS_NULL_POINTER);
            EXPECT(ripe_mesh_copy_parts(m, parts, np), RIPE_STATUS_OK);
            uint32_t next = parts[0].first_index;
            for (size_t k = 0; k < np; k++) {
                CHECK(parts[k].kind == RIPE_PART_STALK || parts[k].kind == RIPE_PART_CALYX);
                CHECK(parts[k].first_index == next && parts[k].index_count % 3 == 0);
                next += parts[k].index_count;
            }
            CHECK(next == ni);
            free(parts);
        }
    }

    /* Determinism: the same inputs give the same bytes. */
    RipeMesh again = {0};
    EXPECT(ripe_mesh_generate(preset, 42, 0.3f, 0, &again), RIPE_STATUS_OK);
    float *pos2 = (float *)malloc(nv * 3 * sizeof(float));
    size_t nv2 = 0;
    EXPECT(ripe_mesh_vertex_count(again, &nv2), RIPE_STATUS_OK);
    CHECK(nv2 == nv);
    if (pos2 != NULL && nv2 == nv) {
        EXPECT(ripe_mesh_copy_positions(again, pos2, nv * 3), RIPE_STATUS_OK);
        CHECK(memcmp(pos, pos2, nv * 3 * sizeof(float)) == 0);
    }
    free(pos2);
    EXPECT(ripe_mesh_free(again), RIPE_STATUS_OK);

    /* A LOD past the chain. */
    RipeMesh none = {5};
    EXPECT(ripe_mesh_generate(preset, 42, 0.3f, info.lod_count, &none),
           RIPE_STATUS_INVALID_ARGUMENT);
    CHECK(none.id == 5);

    /* Free, double free, use after free. */
    EXPECT(ripe_mesh_free(m), RIPE_STATUS_OK);
    EXPECT(ripe_mesh_free(m), RIPE_STATUS_OK);
    EXPECT(ripe_mesh_vertex_count(m, &nv), RIPE_STATUS_INVALID_HANDLE);
    EXPECT(ripe_mesh_copy_positions(m, pos, nv * 3), RIPE_STATUS_INVALID_HANDLE);
    EXPECT(ripe_mesh_copy_indices_u16(m, i16, ni), RIPE_STATUS_INVALID_HANDLE);
    EXPECT(ripe_mesh_copy_interleaved(m, &layout, (uint8_t *)pos, nv * 12),
           RIPE_STATUS_INVALID_HANDLE);
    EXPECT(ripe_mesh_bounds(m, &box), RIPE_STATUS_INVALID_HANDLE);
    EXPECT(ripe_mesh_deviation(m, &dev), RIPE_STATUS_INVALID_HANDLE);
    EXPECT(ripe_mesh_info(m, &info), RIPE_STATUS_INVALID_HANDLE);
    EXPECT(ripe_mesh_part_count(m, &np), RIPE_STATUS_INVALID_HANDLE);
    EXPECT(ripe_mesh_copy_parts(m, NULL, 0), RIPE_STATUS_INVALID_HANDLE);
    EXPECT(ripe_mesh_fits_u16(m, &fits), RIPE_STATUS_INVALID_HANDLE);
    EXPECT(ripe_mesh_free((RipeMesh){0}), RIPE_STATUS_OK);
    /* A preset id is not a mesh. */
    EXPECT(ripe_mesh_vertex_count((RipeMesh){preset.id}, &nv), RIPE_STATUS_INVALID_HANDLE);
    EXPECT(ripe_mesh_free((RipeMesh){preset.id}), RIPE_STATUS_OK);

    /* Floats and handles checked before any work. */
    RipeMesh bad = {9};
    EXPECT(ripe_mesh_generate(preset, 1, NAN, 0, &bad), RIPE_STATUS_INVALID_ARGUMENT);
    CHECK(last_error_contains("deformity"));
    EXPECT(ripe_mesh_generate(preset, 1, INFINITY, 0, &bad), RIPE_STATUS_INVALID_ARGUMENT);
    EXPECT(ripe_mesh_generate(preset, 1, -0.5f, 0, &bad), RIPE_STATUS_INVALID_ARGUMENT);
    EXPECT(ripe_mesh_generate(preset, 1, 1.01f, 0, &bad), RIPE_STATUS_INVALID_ARGUMENT);
    EXPECT(ripe_mesh_generate(preset, 1, 0.5f, 0, NULL), RIPE_STATUS_NULL_POINTER);
    EXPECT(ripe_mesh_generate((RipePreset){0}, 1, 0.5f, 0, &bad), RIPE_STATUS_INVALID_HANDLE);
    CHECK(bad.id == 9);

    free(pos);
    free(nor);
    free(tan);
    free(uv);
    free(i32);
    free(i16);
}

typedef struct {
    uint32_t calls;
    uint32_t last_done;
    uint32_t total;
    int monotonic;
    uint32_t cancel_at; /* 0: never */
} ProgressLog;

static uint8_t on_progress(void *user_data, uint32_t done, uint32_t total) {
    ProgressLog *log = (ProgressLog *)user_data;
    if (done < log->last_done) log->monotonic = 0;
    log->calls++;
    log->last_done = done;
    log->total = total;
    return (log->cancel_at != 0 && log->calls >= log->cancel_at) ? 0 : 1;
}

static void test_batch(RipePreset preset) {
    const uint64_t seeds[3] = {1, 2, 1};
    const float defs[3] = {0.0f, 0.5f, 0.0f};
    RipeMesh out[3] = {{0}, {0}, {0}};
    ProgressLog log = {0, 0, 0, 1, 0};
    EXPECT(ripe_mesh_generate_batch(preset, seeds, defs, 3, 0, 2, on_progress, &log, out, 3),
           RIPE_STATUS_OK);
    CHECK(out[0].id != 0 && out[1].id != 0 && out[2].id != 0);
    CHECK(out[0].id != out[2].id);
    CHECK(log.calls >= 1 && log.monotonic && log.last_done == 3 && log.total == 3);
    size_t n0 = 0, n2 = 0;
    EXPECT(ripe_mesh_vertex_count(out[0], &n0), RIPE_STATUS_OK);
    EXPECT(ripe_mesh_vertex_count(out[2], &n2), RIPE_STATUS_OK);
    CHECK(n0 == n2 && n0 > 0);
    /* Items 0 and 2 are the same stimulus: the same bytes. */
    float *a = (float *)malloc(n0 * 3 * sizeof(float));
    float *b = (float *)malloc(n0 * 3 * sizeof(float));
    if (a && b && n0 == n2) {
        EXPECT(ripe_mesh_copy_positions(out[0], a, n0 * 3), RIPE_STATUS_OK);
        EXPECT(ripe_mesh_copy_positions(out[2], b, n0 * 3), RIPE_STATUS_OK);
        CHECK(memcmp(a, b, n0 * 3 * sizeof(float)) == 0);
    }
    free(a);
    free(b);
    for (int i = 0; i < 3; i++) EXPECT(ripe_mesh_free(out[i]), RIPE_STATUS_OK);

    /* Cancellation from the first callback: no handles made. */
    RipeMesh keep[3] = {{11}, {12}, {13}};
    ProgressLog stop = {0, 0, 0, 1, 1};
    EXPECT(ripe_mesh_generate_batch(preset, seeds, defs, 3, 0, 1, on_progress, &stop, keep, 3),
           RIPE_STATUS_CANCELLED);
    CHECK(keep[0].id == 11 && keep[1].id == 12 && keep[2].id == 13);
    CHECK(stop.calls >= 1);

    /* Bad arguments, rejected before any work. */
    const float nan_defs[3] = {0.1f, NAN, 0.2f};
    EXPECT(ripe_mesh_generate_batch(preset, seeds, nan_defs, 3, 0, 1, NULL, NULL, keep, 3),
           RIPE_STATUS_INVALID_ARGUMENT);
    CHECK(last_error_contains("deformities[1]"));
    EXPECT(ripe_mesh_generate_batch(preset, seeds, defs, 3, 0, 1, NULL, NULL, keep, 2),
           RIPE_STATUS_BUFFER_TOO_SMALL);
    EXPECT(ripe_mesh_generate_batch(preset, NULL, defs, 3, 0, 1, NULL, NULL, keep, 3),
           RIPE_STATUS_NULL_POINTER);
    EXPECT(ripe_mesh_generate_batch(preset, seeds, NULL, 3, 0, 1, NULL, NULL, keep, 3),
           RIPE_STATUS_NULL_POINTER);
    EXPECT(ripe_mesh_generate_batch(preset, seeds, defs, 3, 0, 1, NULL, NULL, NULL, 3),
           RIPE_STATUS_NULL_POINTER);
    EXPECT(ripe_mesh_generate_batch(preset, seeds, defs, 3, 0, 100000, NULL, NULL, keep, 3),
           RIPE_STATUS_INVALID_ARGUMENT);
    EXPECT(ripe_mesh_generate_batch((RipePreset){0}, seeds, defs, 3, 0, 1, NULL, NULL, keep, 3),
           RIPE_STATUS_INVALID_HANDLE);
    /* NULL arrays with zero lengths are empty arrays. */
    EXPECT(ripe_mesh_generate_batch(preset, NULL, NULL, 0, 0, 1, NULL, NULL, NULL, 0),
           RIPE_STATUS_OK);
    EXPECT(ripe_mesh_generate_batch(preset, NULL, defs, 1, 0, 1, NULL, NULL, keep, 3),
           RIPE_STATUS_NULL_POINTER);
    CHECK(keep[0].id == 11 && keep[2].id == 13);
}

#define AGE_SIZE 16u

/* Reads a whole file into a malloc'ed buffer; *len receives its size. */
static char *read_file(const char *path, size_t *len) {
    FILE *f = fopen(path, "rb");
    if (f == NULL) return NULL;
    char *buf = NULL;
    if (fseek(f, 0, SEEK_END) == 0) {
        long n = ftell(f);
        if (n > 0 && fseek(f, 0, SEEK_SET) == 0) {
            buf = (char *)malloc((size_t)n);
            if (buf != NULL && fread(buf, 1, (size_t)n, f) != (size_t)n) {
                free(buf);
                buf = NULL;
            }
            *len = (size_t)n;
        }
    }
    fclose(f);
    return buf;
}

/* Ageing and bakes on the test fruit with p-systems (tests/c/aged_fruit.json). */
static void test_ageing(RipePreset preset) {
    RipeAgeing a = {0};
    RipeAgeingInfo info;
    memset(&info, 0, sizeof info);
    EXPECT(ripe_ageing_new(preset, 9, AGE_SIZE, &a), RIPE_STATUS_OK);
    EXPECT(ripe_ageing_info(a, &info), RIPE_STATUS_OK);
    CHECK(info.psystem_count == 3);
    CHECK(a.id != 0);
    if (a.id == 0) return;
    CHECK(info.size == AGE_SIZE && info.end_days > info.start_days && info.time_step_days > 0);
    const size_t n = (size_t)AGE_SIZE * AGE_SIZE;

    /* Clock. */
    EXPECT(ripe_ageing_step(a, 0.5f), RIPE_STATUS_OK);
    float t = -1.0f;
    EXPECT(ripe_ageing_time(a, &t), RIPE_STATUS_OK);
    CHECK(fabsf(t - (info.start_days + 0.5f)) < 1e-4f);
    EXPECT(ripe_ageing_time(a, NULL), RIPE_STATUS_NULL_POINTER);
    EXPECT(ripe_ageing_step(a, NAN), RIPE_STATUS_INVALID_ARGUMENT);
    EXPECT(ripe_ageing_step(a, -1.0f), RIPE_STATUS_INVALID_ARGUMENT);
    EXPECT(ripe_ageing_step(a, INFINITY), RIPE_STATUS_INVALID_ARGUMENT);
    EXPECT(ripe_ageing_seek(a, NAN), RIPE_STATUS_INVALID_ARGUMENT);
    EXPECT(ripe_ageing_info(a, NULL), RIPE_STATUS_NULL_POINTER);

    /* Seeding by name. */
    size_t need = 0;
    EXPECT(ripe_ageing_psystem_name(a, 0, NULL, 0, &need), RIPE_STATUS_OK);
    char ps[128];
    CHECK(need > 1 && need <= sizeof ps);
    EXPECT(ripe_ageing_psystem_name(a, 0, ps, need - 1, &need), RIPE_STATUS_BUFFER_TOO_SMALL);
    EXPECT(ripe_ageing_psystem_name(a, 0, ps, sizeof ps, &need), RIPE_STATUS_OK);
    EXPECT(ripe_ageing_psystem_name(a, info.psystem_count, NULL, 0, &need),
           RIPE_STATUS_INVALID_ARGUMENT);
    EXPECT(ripe_ageing_seed(a, ps, strlen(ps), 0.5f, 0.5f, 0.02f), RIPE_STATUS_OK);
    EXPECT(ripe_ageing_seed(a, "nope", 4, 0.5f, 0.5f, 0.02f), RIPE_STATUS_UNKNOWN_NAME);
    EXPECT(ripe_ageing_seed(a, ps, strlen(ps), NAN, 0.5f, 0.02f), RIPE_STATUS_INVALID_ARGUMENT);
    EXPECT(ripe_ageing_seed(a, ps, strlen(ps), 0.5f, 2.0f, 0.02f), RIPE_STATUS_INVALID_ARGUMENT);
    EXPECT(ripe_ageing_seed(a, ps, strlen(ps), 0.5f, 0.5f, -0.1f), RIPE_STATUS_INVALID_ARGUMENT);
    EXPECT(ripe_ageing_seed(a, NULL, 3, 0.5f, 0.5f, 0.02f), RIPE_STATUS_NULL_POINTER);

    /* Copies: whole and a rectangle agree. */
    EXPECT(ripe_ageing_seek(a, info.start_days + 0.6f * (info.end_days - info.start_days)),
           RIPE_STATUS_OK);
    uint8_t *alb = (uint8_t *)malloc(4 * n);
    uint16_t *hei = (uint16_t *)malloc(2 * n);
    uint8_t *def = (uint8_t *)malloc(n);
    uint8_t *alb2 = (uint8_t *)malloc(4 * n);
    uint16_t *hei2 = (uint16_t *)malloc(2 * n);
    CHECK(alb && hei && def && alb2 && hei2);
    if (alb && hei && def && alb2 && hei2) {
        EXPECT(ripe_ageing_copy_albedo(a, NULL, alb, 4 * n), RIPE_STATUS_OK);
        EXPECT(ripe_ageing_copy_height(a, NULL, hei, n), RIPE_STATUS_OK);
        EXPECT(ripe_ageing_copy_defect_mask(a, NULL, def, n), RIPE_STATUS_OK);
        RipeRect r = {3, 2, 5, 4};
        uint8_t part[5 * 4 * 4];
        EXPECT(ripe_ageing_copy_albedo(a, &r, part, sizeof part), RIPE_STATUS_OK);
        int same = 1;
        for (uint32_t y = 0; y < r.h; y++) {
            same &= memcmp(part + y * r.w * 4, alb + ((r.y + y) * AGE_SIZE + r.x) * 4,
                           r.w * 4) == 0;
        }
        CHECK(same);
        EXPECT(ripe_ageing_copy_albedo(a, &r, part, sizeof part - 1),
               RIPE_STATUS_BUFFER_TOO_SMALL);
        RipeRect outside = {AGE_SIZE - 1, 0, 2, 1};
        EXPECT(ripe_ageing_copy_albedo(a, &outside, part, sizeof part),
               RIPE_STATUS_INVALID_ARGUMENT);
        RipeRect wrap = {UINT32_MAX, 0, 2, 1};
        EXPECT(ripe_ageing_copy_height(a, &wrap, hei2, n), RIPE_STATUS_INVALID_ARGUMENT);
        EXPECT(ripe_ageing_copy_albedo(a, NULL, NULL, 4 * n), RIPE_STATUS_NULL_POINTER);
        EXPECT(ripe_ageing_copy_height(a, NULL, hei2, n - 1), RIPE_STATUS_BUFFER_TOO_SMALL);
        EXPECT(ripe_ageing_copy_defect_mask(a, NULL, def, n - 1), RIPE_STATUS_BUFFER_TOO_SMALL);

        RipeRect dirty;
        uint8_t changed = 7;
        EXPECT(ripe_ageing_take_dirty(a, &dirty, &changed), RIPE_STATUS_OK);
        CHECK(changed == 1 && dirty.x + dirty.w <= AGE_SIZE && dirty.y + dirty.h <= AGE_SIZE);
        EXPECT(ripe_ageing_take_dirty(a, &dirty, &changed), RIPE_STATUS_OK);
        CHECK(changed == 0 && dirty.w == 0);
        EXPECT(ripe_ageing_take_dirty(a, NULL, &changed), RIPE_STATUS_NULL_POINTER);
        EXPECT(ripe_ageing_take_dirty(a, &dirty, NULL), RIPE_STATUS_NULL_POINTER);

        /* Dirty rectangles per chart: the buffer holds ripe_ageing_max_dirty_rects; a bad
           argument writes nothing and forgets nothing. */
        size_t max_rects = 0, nrects = 99;
        EXPECT(ripe_ageing_max_dirty_rects(a, &max_rects), RIPE_STATUS_OK);
        CHECK(max_rects >= 2 && max_rects <= 64);
        EXPECT(ripe_ageing_max_dirty_rects(a, NULL), RIPE_STATUS_NULL_POINTER);
        RipeAgeing no_ageing = {0};
        EXPECT(ripe_ageing_max_dirty_rects(no_ageing, &max_rects), RIPE_STATUS_INVALID_HANDLE);
        RipeRect rects[64];
        EXPECT(ripe_ageing_step(a, 1.0f), RIPE_STATUS_OK);
        EXPECT(ripe_ageing_take_dirty_rects(a, rects, max_rects - 1, &nrects),
               RIPE_STATUS_BUFFER_TOO_SMALL);
        CHECK(last_error_contains("out_rects"));
        EXPECT(ripe_ageing_take_dirty_rects(a, NULL, max_rects, &nrects), RIPE_STATUS_NULL_POINTER);
        EXPECT(ripe_ageing_take_dirty_rects(a, NULL, 0, &nrects), RIPE_STATUS_NULL_POINTER);
        EXPECT(ripe_ageing_take_dirty_rects(a, rects, max_rects, NULL), RIPE_STATUS_NULL_POINTER);
        EXPECT(ripe_ageing_take_dirty_rects(no_ageing, rects, max_rects, &nrects),
               RIPE_STATUS_INVALID_HANDLE);
        CHECK(nrects == 99);
        EXPECT(ripe_ageing_take_dirty_rects(a, rects, max_rects, &nrects), RIPE_STATUS_OK);
        CHECK(nrects <= max_rects);
        {
            int inside = 1;
            for (size_t k = 0; k < nrects; k++)
                inside &= rects[k].w > 0 && rects[k].h > 0 && rects[k].x + rects[k].w <= AGE_SIZE &&
                          rects[k].y + rects[k].h <= AGE_SIZE;
            CHECK(inside);
        }
        EXPECT(ripe_ageing_take_dirty_rects(a, rects, max_rects, &nrects), RIPE_STATUS_OK);
        CHECK(nrects == 0);
        EXPECT(ripe_ageing_take_dirty(a, &dirty, &changed), RIPE_STATUS_OK);
        CHECK(changed == 0);
        /* The step above moved the clock: the bakes below compare against the texture now. */
        EXPECT(ripe_ageing_copy_albedo(a, NULL, alb, 4 * n), RIPE_STATUS_OK);
        EXPECT(ripe_ageing_copy_height(a, NULL, hei, n), RIPE_STATUS_OK);

        /* Bakes: from the live run (with its seed) and from the preset. */
        RipeAgeingInfo now;
        EXPECT(ripe_ageing_info(a, &now), RIPE_STATUS_OK);
        RipeBake b = {0};
        EXPECT(ripe_bake_from_ageing(a, &b), RIPE_STATUS_OK);
        EXPECT(ripe_bake_composite(b, now.sim_time_days, alb2, 4 * n, hei2, n, NULL, 0),
               RIPE_STATUS_OK);
        CHECK(memcmp(alb, alb2, 4 * n) == 0);
        CHECK(memcmp(hei, hei2, 2 * n) == 0);
        EXPECT(ripe_bake_composite(b, NAN, alb2, 4 * n, hei2, n, NULL, 0),
               RIPE_STATUS_INVALID_ARGUMENT);
        EXPECT(ripe_bake_composite(b, 1.0f, alb2, 4 * n - 1, hei2, n, NULL, 0),
               RIPE_STATUS_BUFFER_TOO_SMALL);
        EXPECT(ripe_bake_composite(b, 1.0f, alb2, 4 * n, NULL, n, NULL, 0),
               RIPE_STATUS_NULL_POINTER);
        EXPECT(ripe_bake_composite(b, 1.0f, alb2, 4 * n, hei2, n, def, n - 1),
               RIPE_STATUS_BUFFER_TOO_SMALL);
        EXPECT(ripe_bake_free(b), RIPE_STATUS_OK);
        EXPECT(ripe_bake_free(b), RIPE_STATUS_OK);
        EXPECT(ripe_bake_composite(b, 1.0f, alb2, 4 * n, hei2, n, NULL, 0),
               RIPE_STATUS_INVALID_HANDLE);

        RipeBake pb = {0};
        EXPECT(ripe_bake_new(preset, 9, AGE_SIZE, &pb), RIPE_STATUS_OK);
        RipeAgeingInfo bi;
        EXPECT(ripe_bake_info(pb, &bi), RIPE_STATUS_OK);
        CHECK(bi.size == AGE_SIZE && bi.time_quantum_days > 0.0f);
        EXPECT(ripe_bake_info(pb, NULL), RIPE_STATUS_NULL_POINTER);
        char bname[64];
        size_t bn = 0;
        EXPECT(ripe_bake_psystem_name(pb, 2, bname, sizeof bname, &bn), RIPE_STATUS_OK);
        CHECK(strcmp(bname, "bruise") == 0 && bn == 7);
        EXPECT(ripe_bake_psystem_name(pb, 3, NULL, 0, &bn), RIPE_STATUS_INVALID_ARGUMENT);
        EXPECT(ripe_bake_psystem_name(pb, 0, bname, 3, &bn), RIPE_STATUS_BUFFER_TOO_SMALL);
        EXPECT(ripe_bake_composite(pb, bi.end_days, alb2, 4 * n, hei2, n, def, n),
               RIPE_STATUS_OK);
        uint16_t *q = (uint16_t *)malloc(2 * n);
        float *f = (float *)malloc(4 * n);
        if (q && f) {
            EXPECT(ripe_bake_copy_arrival_u16(pb, 0, q, n), RIPE_STATUS_OK);
            EXPECT(ripe_bake_copy_arrival_f32(pb, 0, f, n), RIPE_STATUS_OK);
            int agree = 1;
            for (size_t k = 0; k < n; k++) agree &= (q[k] == 65535) == (isinf(f[k]) != 0);
            CHECK(agree);
            EXPECT(ripe_bake_copy_departure_u16(pb, 0, q, n), RIPE_STATUS_OK);
            EXPECT(ripe_bake_copy_departure_f32(pb, 0, f, n), RIPE_STATUS_OK);
            EXPECT(ripe_bake_copy_arrival_u16(pb, bi.psystem_count, q, n),
                   RIPE_STATUS_INVALID_ARGUMENT);
            EXPECT(ripe_bake_copy_arrival_u16(pb, 0, q, n - 1), RIPE_STATUS_BUFFER_TOO_SMALL);
            EXPECT(ripe_bake_copy_departure_f32(pb, 0, NULL, n), RIPE_STATUS_NULL_POINTER);
            uint8_t *cv = (uint8_t *)malloc(n);
            if (cv) {
                EXPECT(ripe_bake_copy_coverage_u8(pb, 0, cv, n), RIPE_STATUS_OK);
                EXPECT(ripe_bake_copy_coverage_u8(pb, 0, cv, n - 1), RIPE_STATUS_BUFFER_TOO_SMALL);
                EXPECT(ripe_bake_copy_coverage_u8(pb, bi.psystem_count, cv, n),
                       RIPE_STATUS_INVALID_ARGUMENT);
                EXPECT(ripe_bake_copy_coverage_u8(pb, 0, NULL, n), RIPE_STATUS_NULL_POINTER);
            }
            free(cv);
        }
        free(q);
        free(f);
        uint8_t rgba[4 * RIPE_RAMP_LEN];
        float hmm[RIPE_RAMP_LEN];
        float dur = -1.0f;
        EXPECT(ripe_bake_copy_ramp(pb, 0, rgba, sizeof rgba, hmm, RIPE_RAMP_LEN, &dur),
               RIPE_STATUS_OK);
        CHECK(dur >= 0.0f);
        EXPECT(ripe_bake_copy_ramp(pb, 0, rgba, sizeof rgba - 1, hmm, RIPE_RAMP_LEN, &dur),
               RIPE_STATUS_BUFFER_TOO_SMALL);
        EXPECT(ripe_bake_copy_ramp(pb, 0, rgba, sizeof rgba, hmm, RIPE_RAMP_LEN, NULL),
               RIPE_STATUS_NULL_POINTER);
        EXPECT(ripe_bake_copy_base_albedo(pb, alb2, 4 * n), RIPE_STATUS_OK);
        EXPECT(ripe_bake_copy_base_albedo(pb, alb2, 4 * n - 1), RIPE_STATUS_BUFFER_TOO_SMALL);
        /* The skin's relief at day 0: not flat (pores, lenticels); bad buffers refused. */
        EXPECT(ripe_bake_copy_base_height(pb, hei2, n), RIPE_STATUS_OK);
        {
            int relief = 0;
            for (size_t k = 0; k < n; k++) relief |= hei2[k] != 32768;
            CHECK(relief);
        }
        EXPECT(ripe_bake_copy_base_height(pb, hei2, n - 1), RIPE_STATUS_BUFFER_TOO_SMALL);
        EXPECT(ripe_bake_copy_base_height(pb, NULL, n), RIPE_STATUS_NULL_POINTER);
        EXPECT(ripe_bake_copy_base_height(pb, (uint16_t *)((uint8_t *)hei2 + 1), n - 1),
               RIPE_STATUS_INVALID_ARGUMENT);
        EXPECT(ripe_bake_copy_base_height((RipeBake){0}, hei2, n), RIPE_STATUS_INVALID_HANDLE);
        {
            float rough = 2.0f;
            EXPECT(ripe_bake_ramp_roughness(pb, 0, &rough), RIPE_STATUS_OK);
            CHECK(rough == -1.0f || (rough >= 0.0f && rough <= 1.0f));
            EXPECT(ripe_bake_ramp_roughness(pb, bi.psystem_count, &rough),
                   RIPE_STATUS_INVALID_ARGUMENT);
            EXPECT(ripe_bake_ramp_roughness(pb, 0, NULL), RIPE_STATUS_NULL_POINTER);
            EXPECT(ripe_bake_ramp_roughness((RipeBake){0}, 0, &rough), RIPE_STATUS_INVALID_HANDLE);
        }
        /* A shelf of that one bake: hand over time, seed a bruise, collect its tiles. */
        RipeShelf sh = {0};
        EXPECT(ripe_shelf_new(&pb, 1, 2, &sh), RIPE_STATUS_OK);
        CHECK(sh.id != 0);
        RipeShelf sh_bad = {0};
        EXPECT(ripe_shelf_new(NULL, 1, 2, &sh_bad), RIPE_STATUS_NULL_POINTER);
        EXPECT(ripe_shelf_new(&pb, 0, 2, &sh_bad), RIPE_STATUS_INVALID_ARGUMENT);
        EXPECT(ripe_shelf_new(&pb, 1, 1000, &sh_bad), RIPE_STATUS_INVALID_ARGUMENT);
        EXPECT(ripe_shelf_new(&pb, 1, 2, NULL), RIPE_STATUS_NULL_POINTER);
        CHECK(sh_bad.id == 0);
        EXPECT(ripe_shelf_set_priority(sh, 0, 1.0f), RIPE_STATUS_OK);
        EXPECT(ripe_shelf_set_priority(sh, 1, 1.0f), RIPE_STATUS_INVALID_ARGUMENT);
        EXPECT(ripe_shelf_set_priority(sh, 0, -1.0f), RIPE_STATUS_INVALID_ARGUMENT);
        EXPECT(ripe_shelf_set_day_offset(sh, 0, 0.5f), RIPE_STATUS_OK);
        EXPECT(ripe_shelf_set_day_offset(sh, 1, 0.5f), RIPE_STATUS_INVALID_ARGUMENT);
        EXPECT(ripe_shelf_set_day_offset(sh, 0, NAN), RIPE_STATUS_INVALID_ARGUMENT);
        EXPECT(ripe_shelf_set_day_offset(sh, 0, INFINITY), RIPE_STATUS_INVALID_ARGUMENT);
        EXPECT(ripe_shelf_set_day_offset(sh, 0, 0.0f), RIPE_STATUS_OK);
        EXPECT(ripe_shelf_advance(sh, bi.start_days + 1.0f), RIPE_STATUS_OK);
        EXPECT(ripe_shelf_advance(sh, NAN), RIPE_STATUS_INVALID_ARGUMENT);
        /* A point on the skin: the atlas layout is per species (band and caps), so the first of
         * a few atlas points that lies in a chart is bruised; the others are refused by name. */
        int seeded = 0;
        static const float su[] = {0.5f, 0.4f, 0.3f, 0.6f}, sv[] = {0.3f, 0.5f, 0.6f, 0.4f, 0.7f};
        for (int j = 0; j < 5 && !seeded; j++)
            for (int i = 0; i < 4 && !seeded; i++) {
                RipeStatus st = ripe_shelf_seed(sh, 0, "bruise", 6, su[i], sv[j], 0.01f);
                if (st == RIPE_STATUS_OK) seeded = 1;
                else CHECK(st == RIPE_STATUS_INVALID_ARGUMENT && last_error_contains("outside every chart"));
            }
        CHECK(seeded);
        EXPECT(ripe_shelf_seed(sh, 0, "nope", 4, 0.5f, 0.3f, 0.01f), RIPE_STATUS_UNKNOWN_NAME);
        EXPECT(ripe_shelf_seed(sh, 7, "bruise", 6, 0.5f, 0.3f, 0.01f), RIPE_STATUS_INVALID_ARGUMENT);
        EXPECT(ripe_shelf_seed(sh, 0, NULL, 6, 0.5f, 0.3f, 0.01f), RIPE_STATUS_NULL_POINTER);
        EXPECT(ripe_shelf_seed(sh, 0, "bruise", 6, NAN, 0.3f, 0.01f), RIPE_STATUS_INVALID_ARGUMENT);
        EXPECT(ripe_shelf_advance(sh, bi.start_days + 2.0f), RIPE_STATUS_OK);
        EXPECT(ripe_shelf_wait_idle(sh), RIPE_STATUS_OK);
        uint32_t tiles = 0;
        EXPECT(ripe_shelf_collect(sh, 1u << 20, &tiles), RIPE_STATUS_OK);
        CHECK(tiles > 0);
        EXPECT(ripe_shelf_collect(sh, 1u << 20, NULL), RIPE_STATUS_NULL_POINTER);
        EXPECT(ripe_shelf_collect(sh, 0, &tiles), RIPE_STATUS_INVALID_ARGUMENT);
        /* The failed collects above replaced nothing: the handed-out tiles are still readable. */
        if (tiles > 0) {
            RipeShelfTile tile = {0};
            EXPECT(ripe_shelf_tile_info(sh, 0, &tile), RIPE_STATUS_OK);
            CHECK(tile.item == 0 && tile.rect.w > 0 && tile.rect.w <= 32);
            EXPECT(ripe_shelf_tile_info(sh, tiles, &tile), RIPE_STATUS_INVALID_ARGUMENT);
            EXPECT(ripe_shelf_tile_info(sh, 0, NULL), RIPE_STATUS_NULL_POINTER);
            size_t texels = (size_t)tile.rect.w * tile.rect.h;
            uint8_t *ta = (uint8_t *)malloc(4 * texels);
            uint16_t *th = (uint16_t *)malloc(2 * texels);
            if (ta && th && texels > 0) {
                EXPECT(ripe_shelf_copy_tile(sh, 0, ta, 4 * texels, th, texels), RIPE_STATUS_OK);
                EXPECT(ripe_shelf_copy_tile(sh, 0, ta, 4 * texels - 1, th, texels),
                       RIPE_STATUS_BUFFER_TOO_SMALL);
                EXPECT(ripe_shelf_copy_tile(sh, 0, NULL, 4 * texels, th, texels),
                       RIPE_STATUS_NULL_POINTER);
                EXPECT(ripe_shelf_copy_tile(sh, tiles, ta, 4 * texels, th, texels),
                       RIPE_STATUS_INVALID_ARGUMENT);
                EXPECT(ripe_shelf_copy_tile(sh, 0, NULL, 0, th, texels), RIPE_STATUS_OK);
            }
            free(ta);
            free(th);
        }
        RipeShelfStats st;
        EXPECT(ripe_shelf_stats(sh, &st), RIPE_STATUS_OK);
        CHECK(st.items == 1 && st.threads == 2 && st.frame >= 2);
        EXPECT(ripe_shelf_stats(sh, NULL), RIPE_STATUS_NULL_POINTER);
        EXPECT(ripe_shelf_free(sh), RIPE_STATUS_OK);
        EXPECT(ripe_shelf_free(sh), RIPE_STATUS_OK);
        EXPECT(ripe_shelf_advance(sh, 1.0f), RIPE_STATUS_INVALID_HANDLE);
        EXPECT(ripe_shelf_set_day_offset(sh, 0, 0.0f), RIPE_STATUS_INVALID_HANDLE);
        EXPECT(ripe_shelf_wait_idle(sh), RIPE_STATUS_INVALID_HANDLE);
        EXPECT(ripe_shelf_stats(sh, &st), RIPE_STATUS_INVALID_HANDLE);
        EXPECT(ripe_bake_free(pb), RIPE_STATUS_OK);
    }
    free(alb);
    free(hei);
    free(def);
    free(alb2);
    free(hei2);

    /* Items from shared per-species data equal items from the preset. */
    RipeAgeingPrep prep = {0};
    EXPECT(ripe_ageing_prep_new(preset, AGE_SIZE, &prep), RIPE_STATUS_OK);
    EXPECT(ripe_ageing_prep_new(preset, 2, &prep), RIPE_STATUS_INVALID_ARGUMENT);
    EXPECT(ripe_ageing_prep_new(preset, AGE_SIZE, NULL), RIPE_STATUS_NULL_POINTER);
    EXPECT(ripe_ageing_prep_new((RipePreset){0}, AGE_SIZE, &prep), RIPE_STATUS_INVALID_HANDLE);
    RipeAgeing s1 = {0}, s2 = {0};
    RipeBake sb = {0};
    EXPECT(ripe_ageing_new_from_prep(prep, 9, &s1), RIPE_STATUS_OK);
    EXPECT(ripe_bake_new_from_prep(prep, 9, &sb), RIPE_STATUS_OK);
    EXPECT(ripe_ageing_new_from_prep(prep, 9, NULL), RIPE_STATUS_NULL_POINTER);
    EXPECT(ripe_bake_new_from_prep(prep, 9, NULL), RIPE_STATUS_NULL_POINTER);
    /* A bake with progress: reports 0 first and `total` last, the same bytes; 0 cancels. */
    RipeBake pb2 = {0};
    {
        ProgressLog log = {0, 0, 0, 1, 0};
        EXPECT(ripe_bake_new_from_prep_with_progress(prep, 9, on_progress, &log, &pb2),
               RIPE_STATUS_OK);
        CHECK(log.monotonic && log.calls >= 2 && log.total > 10 && log.last_done == log.total);
        ProgressLog stop = {0, 0, 0, 1, 1};
        RipeBake none = {77};
        EXPECT(ripe_bake_new_from_prep_with_progress(prep, 9, on_progress, &stop, &none),
               RIPE_STATUS_CANCELLED);
        CHECK(none.id == 77 && stop.calls == 1 && stop.last_done == 0);
        EXPECT(ripe_bake_new_from_prep_with_progress(prep, 9, NULL, NULL, NULL),
               RIPE_STATUS_NULL_POINTER);
        EXPECT(ripe_bake_new_from_prep_with_progress((RipeAgeingPrep){12345}, 9, NULL, NULL,
                                                     &none),
               RIPE_STATUS_INVALID_HANDLE);
    }
    EXPECT(ripe_ageing_prep_free(prep), RIPE_STATUS_OK);
    EXPECT(ripe_bake_new_from_prep_with_progress(prep, 9, NULL, NULL, &pb2),
           RIPE_STATUS_INVALID_HANDLE);
    EXPECT(ripe_ageing_prep_free(prep), RIPE_STATUS_OK);
    EXPECT(ripe_ageing_new_from_prep(prep, 9, &s2), RIPE_STATUS_INVALID_HANDLE);
    EXPECT(ripe_bake_new_from_prep(prep, 9, &sb), RIPE_STATUS_INVALID_HANDLE);
    EXPECT(ripe_ageing_new(preset, 9, AGE_SIZE, &s2), RIPE_STATUS_OK);
    EXPECT(ripe_ageing_seek(s1, 3.0f), RIPE_STATUS_OK);
    EXPECT(ripe_ageing_seek(s2, 3.0f), RIPE_STATUS_OK);
    {
        uint8_t *x = (uint8_t *)malloc(4 * n), *y = (uint8_t *)malloc(4 * n);
        uint16_t *hh = (uint16_t *)malloc(2 * n);
        if (x && y && hh) {
            EXPECT(ripe_ageing_copy_albedo(s1, NULL, x, 4 * n), RIPE_STATUS_OK);
            EXPECT(ripe_ageing_copy_albedo(s2, NULL, y, 4 * n), RIPE_STATUS_OK);
            CHECK(memcmp(x, y, 4 * n) == 0);
            RipeAgeingInfo si;
            EXPECT(ripe_ageing_info(s2, &si), RIPE_STATUS_OK);
            EXPECT(ripe_bake_composite(sb, si.sim_time_days, x, 4 * n, hh, n, NULL, 0),
                   RIPE_STATUS_OK);
            CHECK(memcmp(x, y, 4 * n) == 0);
            EXPECT(ripe_bake_composite(pb2, si.sim_time_days, x, 4 * n, hh, n, NULL, 0),
                   RIPE_STATUS_OK);
            CHECK(memcmp(x, y, 4 * n) == 0);
        }
        free(x);
        free(y);
        free(hh);
    }
    EXPECT(ripe_bake_free(pb2), RIPE_STATUS_OK);
    EXPECT(ripe_ageing_free(s1), RIPE_STATUS_OK);
    EXPECT(ripe_ageing_free(s2), RIPE_STATUS_OK);
    EXPECT(ripe_bake_free(sb), RIPE_STATUS_OK);

    /* Sizes, handles, frees. */
    RipeAgeing none = {3};
    RipeBake noneb = {4};
    EXPECT(ripe_ageing_new(preset, 1, 0, &none), RIPE_STATUS_INVALID_ARGUMENT);
    EXPECT(ripe_ageing_new(preset, 1, 1u << 20, &none), RIPE_STATUS_INVALID_ARGUMENT);
    EXPECT(ripe_ageing_new(preset, 1, AGE_SIZE, NULL), RIPE_STATUS_NULL_POINTER);
    EXPECT(ripe_bake_new(preset, 1, 3, &noneb), RIPE_STATUS_INVALID_ARGUMENT);
    EXPECT(ripe_bake_new((RipePreset){0}, 1, AGE_SIZE, &noneb), RIPE_STATUS_INVALID_HANDLE);
    EXPECT(ripe_bake_from_ageing(a, NULL), RIPE_STATUS_NULL_POINTER);
    CHECK(none.id == 3 && noneb.id == 4);
    EXPECT(ripe_ageing_free(a), RIPE_STATUS_OK);
    EXPECT(ripe_ageing_free(a), RIPE_STATUS_OK);
    EXPECT(ripe_ageing_step(a, 0.1f), RIPE_STATUS_INVALID_HANDLE);
    EXPECT(ripe_ageing_seek(a, 0.1f), RIPE_STATUS_INVALID_HANDLE);
    EXPECT(ripe_ageing_time(a, &t), RIPE_STATUS_INVALID_HANDLE);
    EXPECT(ripe_bake_from_ageing(a, &noneb), RIPE_STATUS_INVALID_HANDLE);
    EXPECT(ripe_ageing_free((RipeAgeing){0}), RIPE_STATUS_OK);
    EXPECT(ripe_bake_free((RipeBake){0}), RIPE_STATUS_OK);
    /* A mesh or preset id is not an ageing manager. */
    EXPECT(ripe_ageing_step((RipeAgeing){preset.id}, 0.1f), RIPE_STATUS_INVALID_HANDLE);
}

/* Several threads generating at once get the same bytes as one. */
typedef struct {
    RipePreset preset;
    RipeStatus status;
    float *positions;
    size_t count;
} GenJob;

static void *generate_job(void *arg) {
    GenJob *job = (GenJob *)arg;
    RipeMesh m = {0};
    job->status = ripe_mesh_generate(job->preset, 77, 0.6f, 1, &m);
    if (job->status != RIPE_STATUS_OK) return NULL;
    job->status = ripe_mesh_vertex_count(m, &job->count);
    if (job->status == RIPE_STATUS_OK) {
        job->positions = (float *)malloc(job->count * 3 * sizeof(float));
        job->status = job->positions == NULL
                          ? RIPE_STATUS_INTERNAL
                          : ripe_mesh_copy_positions(m, job->positions, job->count * 3);
    }
    ripe_mesh_free(m);
    return NULL;
}

/* A manager and a bake for one generated item (ripe_ageing_new_for_item,
 * ripe_bake_new_for_item): a Fuji whose growth joins its body at the calyx end (seed 18,
 * deformity 1) gets its own base texture there; the same seed at deformity 0 (no branch) gets
 * the species' base; live equals baked; progress reports and cancels; bad handles, a mesh of
 * another preset or of LOD 1 and NULL outputs are refused. */
static void test_ageing_for_item(void) {
    enum { SZ = 64 };
    const size_t n = (size_t)SZ * SZ;
    RipePreset fuji = {0}, granny = {0};
    EXPECT(ripe_preset_load_builtin("fuji", 4, &fuji), RIPE_STATUS_OK);
    EXPECT(ripe_preset_load_builtin("granny_smith", 12, &granny), RIPE_STATUS_OK);
    RipeAgeingPrep prep = {0};
    EXPECT(ripe_ageing_prep_new(fuji, SZ, &prep), RIPE_STATUS_OK);
    RipeMesh grown = {0}, plain = {0}, other = {0};
    EXPECT(ripe_mesh_generate(fuji, 18, 1.0f, 0, &grown), RIPE_STATUS_OK);
    EXPECT(ripe_mesh_generate(fuji, 18, 0.0f, 0, &plain), RIPE_STATUS_OK);
    EXPECT(ripe_mesh_generate(granny, 18, 1.0f, 0, &other), RIPE_STATUS_OK);
    RipeBake shared = {0}, own = {0}, flat = {0};
    EXPECT(ripe_bake_new_from_prep(prep, 5, &shared), RIPE_STATUS_OK);
    EXPECT(ripe_bake_new_for_item(prep, grown, 5, NULL, NULL, &own), RIPE_STATUS_OK);
    EXPECT(ripe_bake_new_for_item(prep, plain, 5, NULL, NULL, &flat), RIPE_STATUS_OK);
    RipeAgeing live = {0};
    EXPECT(ripe_ageing_new_for_item(prep, grown, 5, &live), RIPE_STATUS_OK);
    uint8_t *a = (uint8_t *)malloc(4 * n), *b = (uint8_t *)malloc(4 * n),
            *c = (uint8_t *)malloc(4 * n);
    uint16_t *h = (uint16_t *)malloc(2 * n);
    if (a && b && c && h) {
        EXPECT(ripe_bake_copy_base_albedo(shared, a, 4 * n), RIPE_STATUS_OK);
        EXPECT(ripe_bake_copy_base_albedo(own, b, 4 * n), RIPE_STATUS_OK);
        EXPECT(ripe_bake_copy_base_albedo(flat, c, 4 * n), RIPE_STATUS_OK);
        size_t differ = 0;
        for (size_t i = 0; i < 4 * n; i++) differ += a[i] != b[i];
        CHECK(differ > 0);
        CHECK(memcmp(a, c, 4 * n) == 0);
        EXPECT(ripe_ageing_seek(live, 4.0f), RIPE_STATUS_OK);
        RipeAgeingInfo info = {0};
        EXPECT(ripe_ageing_info(live, &info), RIPE_STATUS_OK);
        EXPECT(ripe_ageing_copy_albedo(live, NULL, a, 4 * n), RIPE_STATUS_OK);
        EXPECT(ripe_bake_composite(own, info.sim_time_days, b, 4 * n, h, n, NULL, 0),
               RIPE_STATUS_OK);
        CHECK(memcmp(a, b, 4 * n) == 0);
    } else {
        failed++;
    }
    free(a);
    free(b);
    free(c);
    free(h);
    /* Bad input: NULL outputs, null and stale handles, a mesh of another preset. */
    RipeBake none = {77};
    RipeAgeing nolive = {78};
    EXPECT(ripe_bake_new_for_item(prep, grown, 5, NULL, NULL, NULL), RIPE_STATUS_NULL_POINTER);
    EXPECT(ripe_ageing_new_for_item(prep, grown, 5, NULL), RIPE_STATUS_NULL_POINTER);
    EXPECT(ripe_bake_new_for_item((RipeAgeingPrep){0}, grown, 5, NULL, NULL, &none),
           RIPE_STATUS_INVALID_HANDLE);
    EXPECT(ripe_bake_new_for_item(prep, (RipeMesh){0}, 5, NULL, NULL, &none),
           RIPE_STATUS_INVALID_HANDLE);
    EXPECT(ripe_ageing_new_for_item(prep, (RipeMesh){0}, 5, &nolive), RIPE_STATUS_INVALID_HANDLE);
    EXPECT(ripe_bake_new_for_item(prep, other, 5, NULL, NULL, &none),
           RIPE_STATUS_INVALID_ARGUMENT);
    CHECK(last_error_contains("preset"));
    EXPECT(ripe_ageing_new_for_item(prep, other, 5, &nolive), RIPE_STATUS_INVALID_ARGUMENT);
    CHECK(none.id == 77 && nolive.id == 78);
    /* LOD 1 of the same item finds other joins than LOD 0: refused, naming the LOD. */
    RipeMesh coarse = {0};
    EXPECT(ripe_mesh_generate(fuji, 18, 1.0f, 1, &coarse), RIPE_STATUS_OK);
    EXPECT(ripe_bake_new_for_item(prep, coarse, 5, NULL, NULL, &none),
           RIPE_STATUS_INVALID_ARGUMENT);
    CHECK(last_error_contains("LOD 1"));
    EXPECT(ripe_ageing_new_for_item(prep, coarse, 5, &nolive), RIPE_STATUS_INVALID_ARGUMENT);
    CHECK(last_error_contains("LOD 0"));
    CHECK(none.id == 77 && nolive.id == 78);
    EXPECT(ripe_mesh_free(coarse), RIPE_STATUS_OK);
    /* With progress: 0 first, `total` last, the same bytes as without; 0 from the first
     * callback cancels with no handle. */
    {
        ProgressLog log = {0, 0, 0, 1, 0};
        RipeBake pb = {0};
        EXPECT(ripe_bake_new_for_item(prep, grown, 5, on_progress, &log, &pb), RIPE_STATUS_OK);
        CHECK(log.monotonic && log.calls >= 2 && log.total > 10 && log.last_done == log.total);
        uint8_t *x = (uint8_t *)malloc(4 * n), *y = (uint8_t *)malloc(4 * n);
        if (x && y) {
            EXPECT(ripe_bake_copy_base_albedo(own, x, 4 * n), RIPE_STATUS_OK);
            EXPECT(ripe_bake_copy_base_albedo(pb, y, 4 * n), RIPE_STATUS_OK);
            CHECK(memcmp(x, y, 4 * n) == 0);
        } else {
            failed++;
        }
        free(x);
        free(y);
        EXPECT(ripe_bake_free(pb), RIPE_STATUS_OK);
        ProgressLog stop = {0, 0, 0, 1, 1};
        EXPECT(ripe_bake_new_for_item(prep, grown, 5, on_progress, &stop, &none),
               RIPE_STATUS_CANCELLED);
        CHECK(none.id == 77 && stop.calls == 1 && stop.last_done == 0);
    }
    EXPECT(ripe_mesh_free(grown), RIPE_STATUS_OK);
    EXPECT(ripe_bake_new_for_item(prep, grown, 5, NULL, NULL, &none), RIPE_STATUS_INVALID_HANDLE);
    EXPECT(ripe_ageing_new_for_item(prep, grown, 5, &nolive), RIPE_STATUS_INVALID_HANDLE);
    EXPECT(ripe_ageing_prep_free(prep), RIPE_STATUS_OK);
    EXPECT(ripe_bake_new_for_item(prep, plain, 5, NULL, NULL, &none), RIPE_STATUS_INVALID_HANDLE);
    EXPECT(ripe_ageing_new_for_item(prep, plain, 5, &nolive), RIPE_STATUS_INVALID_HANDLE);
    CHECK(none.id == 77 && nolive.id == 78);
    EXPECT(ripe_ageing_free(live), RIPE_STATUS_OK);
    EXPECT(ripe_bake_free(shared), RIPE_STATUS_OK);
    EXPECT(ripe_bake_free(own), RIPE_STATUS_OK);
    EXPECT(ripe_bake_free(flat), RIPE_STATUS_OK);
    EXPECT(ripe_mesh_free(plain), RIPE_STATUS_OK);
    EXPECT(ripe_mesh_free(other), RIPE_STATUS_OK);
    EXPECT(ripe_preset_free(fuji), RIPE_STATUS_OK);
    EXPECT(ripe_preset_free(granny), RIPE_STATUS_OK);
}

static void test_threads(RipePreset preset) {
    enum { JOBS = 3 };
    GenJob jobs[JOBS];
    pthread_t threads[JOBS];
    int started[JOBS];
    for (int i = 0; i < JOBS; i++) {
        jobs[i].preset = preset;
        jobs[i].status = RIPE_STATUS_INTERNAL;
        jobs[i].positions = NULL;
        jobs[i].count = 0;
        started[i] = pthread_create(&threads[i], NULL, generate_job, &jobs[i]) == 0;
        CHECK(started[i]);
    }
    for (int i = 0; i < JOBS; i++) {
        if (started[i]) pthread_join(threads[i], NULL);
        EXPECT(jobs[i].status, RIPE_STATUS_OK);
    }
    for (int i = 1; i < JOBS; i++) {
        CHECK(jobs[i].count == jobs[0].count && jobs[0].count > 0);
        CHECK(jobs[i].positions != NULL && jobs[0].positions != NULL &&
              jobs[i].count == jobs[0].count &&
              memcmp(jobs[i].positions, jobs[0].positions, jobs[0].count * 3 * sizeof(float)) == 0);
    }
    for (int i = 0; i < JOBS; i++) free(jobs[i].positions);
}

/* Every LOD from one generation, and batches asking for every LOD (item-major). */
static void test_lods(RipePreset preset) {
    uint32_t n = 0;
    EXPECT(ripe_preset_lod_count(preset, &n), RIPE_STATUS_OK);
    CHECK(n == 2); /* tests/c/aged_fruit.json names two triangle targets */
    EXPECT(ripe_preset_lod_count(preset, NULL), RIPE_STATUS_NULL_POINTER);
    EXPECT(ripe_preset_lod_count((RipePreset){0}, &n), RIPE_STATUS_INVALID_HANDLE);
    if (n != 2) return;
    RipeMesh lods[2] = {{1}, {1}};
    EXPECT(ripe_mesh_generate_lods(preset, 5, 0.2f, lods, 1), RIPE_STATUS_BUFFER_TOO_SMALL);
    EXPECT(ripe_mesh_generate_lods(preset, 5, NAN, lods, 2), RIPE_STATUS_INVALID_ARGUMENT);
    EXPECT(ripe_mesh_generate_lods(preset, 5, 0.2f, NULL, 2), RIPE_STATUS_NULL_POINTER);
    CHECK(lods[0].id == 1 && lods[1].id == 1);
    EXPECT(ripe_mesh_generate_lods(preset, 5, 0.2f, lods, 2), RIPE_STATUS_OK);
    size_t v0 = 0, v1 = 0;
    RipeMeshInfo i1;
    EXPECT(ripe_mesh_vertex_count(lods[0], &v0), RIPE_STATUS_OK);
    EXPECT(ripe_mesh_vertex_count(lods[1], &v1), RIPE_STATUS_OK);
    EXPECT(ripe_mesh_info(lods[1], &i1), RIPE_STATUS_OK);
    CHECK(v1 < v0 && i1.lod == 1 && i1.lod_count == 2);
    /* The same LOD 1 from a single call has the same bytes. */
    RipeMesh single = {0};
    EXPECT(ripe_mesh_generate(preset, 5, 0.2f, 1, &single), RIPE_STATUS_OK);
    float *a = (float *)malloc(v1 * 3 * sizeof(float));
    float *b = (float *)malloc(v1 * 3 * sizeof(float));
    if (a && b) {
        EXPECT(ripe_mesh_copy_positions(lods[1], a, v1 * 3), RIPE_STATUS_OK);
        EXPECT(ripe_mesh_copy_positions(single, b, v1 * 3), RIPE_STATUS_OK);
        CHECK(memcmp(a, b, v1 * 3 * sizeof(float)) == 0);
    }
    /* A batch of one item with every LOD: item-major, LOD 0 first. */
    const uint64_t seeds[1] = {5};
    const float defs[1] = {0.2f};
    RipeMesh all[2] = {{0}, {0}};
    EXPECT(ripe_mesh_generate_batch(preset, seeds, defs, 1, RIPE_ALL_LODS, 1, NULL, NULL, all, 1),
           RIPE_STATUS_BUFFER_TOO_SMALL);
    EXPECT(ripe_mesh_generate_batch(preset, seeds, defs, 1, RIPE_ALL_LODS, 1, NULL, NULL, all, 2),
           RIPE_STATUS_OK);
    size_t va = 0;
    EXPECT(ripe_mesh_vertex_count(all[1], &va), RIPE_STATUS_OK);
    CHECK(va == v1);
    if (a && b && va == v1) {
        EXPECT(ripe_mesh_copy_positions(all[1], b, v1 * 3), RIPE_STATUS_OK);
        CHECK(memcmp(a, b, v1 * 3 * sizeof(float)) == 0);
    }
    free(a);
    free(b);
    RipeMesh untouched = {3};
    EXPECT(ripe_mesh_generate(preset, 5, 0.2f, RIPE_ALL_LODS, &untouched),
           RIPE_STATUS_INVALID_ARGUMENT);
    CHECK(untouched.id == 3);
    for (int i = 0; i < 2; i++) {
        EXPECT(ripe_mesh_free(lods[i]), RIPE_STATUS_OK);
        EXPECT(ripe_mesh_free(all[i]), RIPE_STATUS_OK);
    }
    EXPECT(ripe_mesh_free(single), RIPE_STATUS_OK);
}

/* Calibrated levels and grades: kept small, since these calls generate (Valgrind runs this). */
static void test_levels_and_grades(void) {
    RipePreset p = {0};
    EXPECT(ripe_preset_load_builtin("banana", 6, &p), RIPE_STATUS_OK);
    RipeLevelItem item;
    memset(&item, 0x5a, sizeof item);
    EXPECT(ripe_level_find(p, 4, 1, 0, &item), RIPE_STATUS_INVALID_ARGUMENT);
    CHECK(last_error_contains("levels"));
    EXPECT(ripe_level_find(p, 4, 1, 11, &item), RIPE_STATUS_INVALID_ARGUMENT);
    EXPECT(ripe_level_find(p, 4, 0, 4, &item), RIPE_STATUS_INVALID_ARGUMENT);
    CHECK(last_error_contains("level"));
    EXPECT(ripe_level_find(p, 4, 5, 4, &item), RIPE_STATUS_INVALID_ARGUMENT);
    EXPECT(ripe_level_find(p, 4, 1, 4, NULL), RIPE_STATUS_NULL_POINTER);
    EXPECT(ripe_level_find((RipePreset){0}, 4, 1, 4, &item), RIPE_STATUS_INVALID_HANDLE);
    CHECK(item.seed == 0x5a5a5a5a5a5a5a5aULL); /* untouched by the failures */
    EXPECT(ripe_level_find(p, 4, 1, 1, &item), RIPE_STATUS_OK);
    CHECK(item.seed == 4 && item.level == 1 && item.levels == 1);
    CHECK(item.deformity >= 0.0f && item.deformity <= 1.0f);
    CHECK(item.band_lo <= item.deviation && item.deviation <= item.band_hi);

    float days[2] = {0.0f, 0.0f};
    RipeAgeingInfo info;
    RipeAgeing probe = {0};
    EXPECT(ripe_ageing_new(p, 1, 8, &probe), RIPE_STATUS_OK);
    EXPECT(ripe_ageing_info(probe, &info), RIPE_STATUS_OK);
    EXPECT(ripe_ageing_free(probe), RIPE_STATUS_OK);
    days[0] = info.start_days;
    days[1] = info.end_days;
    RipeGrade g[2];
    memset(g, 0x5a, sizeof g);
    EXPECT(ripe_grade(p, 3, 0.2f, 8, NULL, 0, days, 2, g, 1), RIPE_STATUS_BUFFER_TOO_SMALL);
    EXPECT(ripe_grade(p, 3, NAN, 8, NULL, 0, days, 2, g, 2), RIPE_STATUS_INVALID_ARGUMENT);
    EXPECT(ripe_grade(p, 3, 0.2f, 7, NULL, 0, days, 2, g, 2), RIPE_STATUS_INVALID_ARGUMENT);
    EXPECT(ripe_grade(p, 3, 0.2f, 8, "nope", 4, days, 2, g, 2), RIPE_STATUS_UNKNOWN_NAME);
    EXPECT(ripe_grade(p, 3, 0.2f, 8, NULL, 0, NULL, 2, g, 2), RIPE_STATUS_NULL_POINTER);
    EXPECT(ripe_grade(p, 3, 0.2f, 8, NULL, 0, days, 2, NULL, 2), RIPE_STATUS_NULL_POINTER);
    EXPECT(ripe_grade((RipePreset){0}, 3, 0.2f, 8, NULL, 0, days, 2, g, 2),
           RIPE_STATUS_INVALID_HANDLE);
    float late[1] = {info.end_days + 1.0f};
    EXPECT(ripe_grade(p, 3, 0.2f, 8, NULL, 0, late, 1, g, 2), RIPE_STATUS_INVALID_ARGUMENT);
    CHECK(last_error_contains("days[0]"));
    CHECK(g[0].class_ == 0x5a5a5a5aU); /* untouched by the failures */
    EXPECT(ripe_grade(p, 3, 0.2f, 8, NULL, 0, days, 2, g, 2), RIPE_STATUS_OK);
    CHECK(g[0].day == days[0] && g[1].day == days[1]);
    CHECK(g[0].class_ <= RIPE_CLASS_OUT_OF_GRADE && g[1].class_ <= RIPE_CLASS_OUT_OF_GRADE);
    CHECK(g[1].class_ >= g[0].class_); /* never improves */
    CHECK(g[0].size_mm > 100.0f && g[0].size_mm < 300.0f); /* a banana's length */

    /* Rest pose: a banana set down upright falls onto its side. */
    RipeMesh m = {0};
    EXPECT(ripe_mesh_generate(p, 3, 0.2f, 0, &m), RIPE_STATUS_OK);
    RipeRestPose pose;
    memset(&pose, 0x5a, sizeof pose);
    EXPECT(ripe_mesh_rest_pose(m, 7, &pose), RIPE_STATUS_INVALID_ARGUMENT);
    CHECK(last_error_contains("mode"));
    EXPECT(ripe_mesh_rest_pose(m, RIPE_REST_PLACED, NULL), RIPE_STATUS_NULL_POINTER);
    EXPECT(ripe_mesh_rest_pose((RipeMesh){0}, RIPE_REST_PLACED, &pose), RIPE_STATUS_INVALID_HANDLE);
    {
        RipeRestPose fresh;
        memset(&fresh, 0x5a, sizeof fresh);
        CHECK(memcmp(&fresh, &pose, sizeof pose) == 0); /* the failures wrote nothing */
    }
    EXPECT(ripe_mesh_rest_pose(m, RIPE_REST_PLACED, &pose), RIPE_STATUS_OK);
    CHECK(fabsf(pose.down[1]) < 0.3f && pose.com_height_m > 0.005f && pose.com_height_m < 0.05f);
    float q2 = pose.rotation[0] * pose.rotation[0] + pose.rotation[1] * pose.rotation[1] +
               pose.rotation[2] * pose.rotation[2] + pose.rotation[3] * pose.rotation[3];
    CHECK(fabsf(q2 - 1.0f) < 1e-4f); /* a unit quaternion */
    RipeRestPose dropped;
    EXPECT(ripe_mesh_rest_pose(m, RIPE_REST_DROPPED, &dropped), RIPE_STATUS_OK);
    CHECK(dropped.com_height_m <= pose.com_height_m + 1e-6f);

    /* Shelf facts: the banana lies, laid along x; bad input refused with nothing written. */
    RipeShelfFacts facts;
    memset(&facts, 0x5a, sizeof facts);
    EXPECT(ripe_mesh_shelf_facts(m, NULL), RIPE_STATUS_NULL_POINTER);
    CHECK(last_error_contains("out_facts"));
    EXPECT(ripe_mesh_shelf_facts((RipeMesh){0}, &facts), RIPE_STATUS_INVALID_HANDLE);
    {
        RipeShelfFacts fresh;
        memset(&fresh, 0x5a, sizeof fresh);
        CHECK(memcmp(&fresh, &facts, sizeof facts) == 0); /* the failures wrote nothing */
    }
    EXPECT(ripe_mesh_shelf_facts(m, &facts), RIPE_STATUS_OK);
    CHECK(facts.lying == 1);
    CHECK(facts.rested_max[0] - facts.rested_min[0] > 2.0f * (facts.rested_max[2] - facts.rested_min[2]));
    CHECK(facts.volume_m3 > 5e-5 && facts.volume_m3 < 1e-3); /* 50 to 1000 cm³ */
    float f2 = facts.rotation[0] * facts.rotation[0] + facts.rotation[1] * facts.rotation[1] +
               facts.rotation[2] * facts.rotation[2] + facts.rotation[3] * facts.rotation[3];
    CHECK(fabsf(f2 - 1.0f) < 1e-4f);
    EXPECT(ripe_mesh_free(m), RIPE_STATUS_OK);
    /* A freed handle is refused by name, and nothing is written. */
    memset(&facts, 0x5a, sizeof facts);
    EXPECT(ripe_mesh_shelf_facts(m, &facts), RIPE_STATUS_INVALID_HANDLE);
    {
        RipeShelfFacts fresh;
        memset(&fresh, 0x5a, sizeof fresh);
        CHECK(memcmp(&fresh, &facts, sizeof facts) == 0);
    }
    EXPECT(ripe_preset_free(p), RIPE_STATUS_OK);
}

/* ASTC compression of an RGBA8 level: sizes, a round of real data, and every bad input
 * (NULL, wrong footprint, wrong lengths, a short output) refused by name with nothing written. */
static void test_astc(void) {
    enum { W = 20, H = 14 };
    static uint8_t px[W * H * 4];
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            uint8_t *p = px + 4 * (y * W + x);
            p[0] = (uint8_t)(x * 7); p[1] = (uint8_t)(y * 5); p[2] = 128; p[3] = (uint8_t)(255 - x);
        }
    size_t n = ripe_astc_encoded_len(W, H, 6, 6);
    CHECK(n == 4 * 3 * 16);
    CHECK(ripe_astc_encoded_len(W, H, 7, 7) == 0);
    CHECK(ripe_astc_encoded_len(0, H, 6, 6) == 0);
    CHECK(ripe_astc_encoded_len(W, 16385, 6, 6) == 0);
    uint8_t *out = malloc(n);
    uint8_t *again = malloc(n);
    CHECK(out != NULL && again != NULL);
    if (!out || !again) { free(out); free(again); return; }
    EXPECT(ripe_astc_encode_rgba8(px, sizeof px, W, H, 6, 6, out, n), RIPE_STATUS_OK);
    EXPECT(ripe_astc_encode_rgba8(px, sizeof px, W, H, 6, 6, again, n), RIPE_STATUS_OK);
    CHECK(memcmp(out, again, n) == 0);
    memset(again, 0xAA, n);
    EXPECT(ripe_astc_encode_rgba8(NULL, sizeof px, W, H, 6, 6, again, n), RIPE_STATUS_NULL_POINTER);
    CHECK(last_error_contains("pixels"));
    EXPECT(ripe_astc_encode_rgba8(px, sizeof px, W, H, 6, 6, NULL, n), RIPE_STATUS_NULL_POINTER);
    CHECK(last_error_contains("out"));
    EXPECT(ripe_astc_encode_rgba8(px, sizeof px, W, H, 7, 7, again, n), RIPE_STATUS_INVALID_ARGUMENT);
    CHECK(last_error_contains("footprint"));
    EXPECT(ripe_astc_encode_rgba8(px, sizeof px - 4, W, H, 6, 6, again, n), RIPE_STATUS_INVALID_ARGUMENT);
    CHECK(last_error_contains("pixels"));
    EXPECT(ripe_astc_encode_rgba8(px, 0, 0, 0, 6, 6, again, n), RIPE_STATUS_INVALID_ARGUMENT);
    CHECK(last_error_contains("width/height"));
    EXPECT(ripe_astc_encode_rgba8(px, sizeof px, W, H, 6, 6, again, n - 1), RIPE_STATUS_BUFFER_TOO_SMALL);
    int untouched = 1;
    for (size_t i = 0; i < n; i++) untouched &= again[i] == 0xAA;
    CHECK(untouched);
    free(out);
    free(again);
}

int main(int argc, char **argv) {
    RipePreset first = {0};
    test_versions_and_statuses();
    test_last_error();
    test_presets(&first);
    test_preset_json(first);
    test_levels_and_grades();
    test_astc();
    test_ageing_for_item();
    if (first.id != 0) {
        test_mesh(first);
        test_batch(first);
        EXPECT(ripe_preset_free(first), RIPE_STATUS_OK);
    } else {
        failed++;
        fprintf(stderr, "FAIL: no built-in preset loaded; mesh and batch tests not run\n");
    }
    /* The test fruit with p-systems: concurrency and ageing. */
    size_t json_len = 0;
    char *json = argc > 1 ? read_file(argv[1], &json_len) : NULL;
    RipePreset aged = {0};
    if (json != NULL) {
        EXPECT(ripe_preset_load_json(json, json_len, &aged), RIPE_STATUS_OK);
        free(json);
    }
    if (aged.id != 0) {
        test_threads(aged);
        test_lods(aged);
        test_ageing(aged);
        EXPECT(ripe_preset_free(aged), RIPE_STATUS_OK);
    } else {
        failed++;
        fprintf(stderr, "FAIL: pass tests/c/aged_fruit.json (readable) as the first argument\n");
    }
    printf("%d passed, %d failed\n", passed, failed);
    return failed == 0 ? 0 : 1;
}
