/*
 * test_fed_frames - the runtime's frame loop (fed_frames.h), run by a real
 * federate in lockstep on its own domain (126, loopback, a partition of
 * this process), with steps that record what they are called with:
 *
 *  - the frames go from the first tick to the run's end by the period
 *    (5: 0..20 of a 25-tick run; 3: 0..24; from 10 when the run resumes
 *    there), each in the order before, the craft one after the other, the
 *    second pass, after, report; report once more, last, when they end;
 *  - a step that returns > 0 ends the frames there and the loop returns 0;
 *    one that fails ends them with -1 and its message, report still last;
 *  - a federate with a frame of its own gets it once a frame with the
 *    frame's release time, and no craft step;
 *  - a writer <= 0 in the acknowledgement list is skipped.
 * Every loop is bounded by the run's 25 ticks.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "fed.h"
#include "fed_fixture.h"
#include "fed_frames.h"
#include "fed_run.h"

#define DOMAIN 126
#define RUN_TICKS 25
#define MAX_EVENTS 256

typedef struct event {
    char what;      /* 'b' before, 'c' craft, 't' second pass, 'a' after, 'r' report, 'f' frame */
    int k;          /* the craft, or report's last */
    long long T;
} event;

typedef struct recorder {
    event ev[MAX_EVENTS];
    int n;
    long long stop_at, fail_at; /* the craft step returns 1 / -1 at this tick; -1 never */
    double release_s;           /* the frame's, as the frame step got it */
} recorder;

static void note(recorder *r, char what, int k, long long T)
{
    if (r->n < MAX_EVENTS)
        r->ev[r->n++] = (event){what, k, T};
}

static int before(void *ctx, long long T, char *err, size_t err_size)
{
    (void)err;
    (void)err_size;
    note(ctx, 'b', -1, T);
    return 0;
}

static int craft(void *ctx, int k, long long T, double budget_end_s, char *err, size_t err_size)
{
    recorder *r = ctx;
    (void)budget_end_s;
    note(r, 'c', k, T);
    if (T == r->stop_at)
        return 1;
    if (T == r->fail_at) {
        snprintf(err, err_size, "craft %d failed at tick %lld", k, T);
        return -1;
    }
    return 0;
}

static int then(void *ctx, int k, long long T, double budget_end_s, char *err, size_t err_size)
{
    (void)budget_end_s;
    (void)err;
    (void)err_size;
    note(ctx, 't', k, T);
    return 0;
}

static void after(void *ctx, long long T, double release_s)
{
    (void)release_s;
    note(ctx, 'a', -1, T);
}

static void report(void *ctx, int last)
{
    note(ctx, 'r', last, -1);
}

static int frame(void *ctx, long long T, double release_s, char *err, size_t err_size)
{
    recorder *r = ctx;
    (void)err;
    (void)err_size;
    r->release_s = release_s;
    note(r, 'f', -1, T);
    return 0;
}

static lcac_fed *join(void)
{
    char exercise[32];
    snprintf(exercise, sizeof exercise, "frames-%d", (int)getpid());
    return fed_fixture_join("frames", "media", exercise, DOMAIN, 1, 2);
}

/* A run of RUN_TICKS as lcac_fed_run_start leaves it, without its START. */
static void run_of(lcac_fed_run *run, lcac_fed *f)
{
    memset(run, 0, sizeof *run);
    run->fed = f;
    run->run_ticks = RUN_TICKS;
    run->end = RUN_TICKS;
}

static lcac_fed_frames frames_of(lcac_fed *f, lcac_fed_run *run, recorder *r)
{
    const lcac_fed_frames fr = {.fed = f, .run = run, .first = 0,
                                .period_ticks = 5, .budget = 0.5, .ncraft = 2, .ctx = r,
                                .before = before, .craft = craft, .craft_then = then,
                                .budget_then = 0.8, .after = after, .report = report,
                                .ack = {0}, .nack = 1};
    return fr;
}

static recorder *recorder_new(void)
{
    recorder *r = calloc(1, sizeof *r);
    assert_non_null(r);
    r->stop_at = r->fail_at = -1;
    return r;
}

/* Each test's federate, run, recorder and frames (cmocka's state). */
typedef struct fixture {
    lcac_fed *f;
    lcac_fed_run run;
    recorder *r;
    lcac_fed_frames fr;
} fixture;

static int fixture_up(void **state)
{
    fixture *x = calloc(1, sizeof *x);
    assert_non_null(x);
    x->f = join();
    run_of(&x->run, x->f);
    x->r = recorder_new();
    x->fr = frames_of(x->f, &x->run, x->r);
    *state = x;
    return 0;
}

static int fixture_down(void **state)
{
    fixture *x = *state;
    free(x->r);
    lcac_fed_resign(x->f);
    free(x);
    return 0;
}

/* The events of one whole frame T of the two craft, at ev[i]. */
static void assert_frame(const recorder *r, int i, long long T)
{
    static const char order[] = "bccttar";
    static const int ks[] = {-1, 0, 1, 0, 1, -1, 0};
    for (int j = 0; j < 7; j++) {
        assert_true(i + j < r->n);
        assert_int_equal(r->ev[i + j].what, order[j]);
        assert_int_equal(r->ev[i + j].k, ks[j]);
        if (order[j] != 'r')
            assert_int_equal(r->ev[i + j].T, T);
    }
}

static void frames_in_order_to_the_end(void **state)
{
    fixture *x = *state;
    recorder *r = x->r;
    char err[256] = "";
    assert_int_equal(lcac_fed_frames_run(&x->fr, err, sizeof err), 0);
    assert_int_equal(r->n, 5 * 7 + 1); /* frames 0, 5, 10, 15, 20; then the last report */
    for (int i = 0; i < 5; i++)
        assert_frame(r, 7 * i, 5LL * i);
    assert_int_equal(r->ev[35].what, 'r');
    assert_int_equal(r->ev[35].k, 1);
}

static void visual_period_and_a_later_first(void **state)
{
    fixture *x = *state;
    recorder *r = x->r;
    lcac_fed_frames *fr = &x->fr;
    fr->period_ticks = 3;
    fr->craft_then = NULL;
    fr->before = NULL;
    char err[256] = "";
    assert_int_equal(lcac_fed_frames_run(fr, err, sizeof err), 0);
    long long want = 0;
    int frames = 0;
    for (int i = 0; i < r->n; i++)
        if (r->ev[i].what == 'a') {
            assert_int_equal(r->ev[i].T, want);
            want += 3;
            frames++;
        }
    assert_int_equal(frames, 9); /* 0, 3, ..., 24 */
    r->n = 0;
    fr->period_ticks = 5;
    fr->first = 10;
    assert_int_equal(lcac_fed_frames_run(fr, err, sizeof err), 0);
    assert_int_equal(r->ev[0].T, 10);
    assert_int_equal(r->ev[r->n - 2].what, 'r'); /* frame 20's report, then the last */
    assert_int_equal(r->ev[r->n - 3].T, 20);
}

static void a_stop_ends_the_frames_a_failure_too(void **state)
{
    fixture *x = *state;
    recorder *r = x->r;
    r->stop_at = 10;
    char err[256] = "";
    assert_int_equal(lcac_fed_frames_run(&x->fr, err, sizeof err), 0);
    /* frames 0 and 5 whole, frame 10 to its first craft, then the last report */
    assert_int_equal(r->n, 2 * 7 + 2 + 1);
    assert_int_equal(r->ev[15].what, 'c');
    assert_int_equal(r->ev[15].T, 10);
    assert_int_equal(r->ev[16].what, 'r');
    assert_int_equal(r->ev[16].k, 1);

    r->n = 0;
    r->stop_at = -1;
    r->fail_at = 15;
    run_of(&x->run, x->f);
    err[0] = '\0';
    assert_int_equal(lcac_fed_frames_run(&x->fr, err, sizeof err), -1);
    assert_string_equal(err, "craft 0 failed at tick 15");
    assert_int_equal(r->ev[r->n - 1].what, 'r');
    assert_int_equal(r->ev[r->n - 1].k, 1);
    for (int i = 0; i < r->n; i++)
        assert_true(r->ev[i].T <= 15);
}

static void a_frame_of_its_own(void **state)
{
    fixture *x = *state;
    recorder *r = x->r;
    x->fr.frame = frame;
    x->fr.before = NULL;
    x->fr.after = NULL;
    const double t0 = lcac_fed_monotonic_s();
    char err[256] = "";
    assert_int_equal(lcac_fed_frames_run(&x->fr, err, sizeof err), 0);
    int frames = 0;
    for (int i = 0; i < r->n; i++) {
        assert_true(r->ev[i].what == 'f' || r->ev[i].what == 'r');
        frames += r->ev[i].what == 'f';
    }
    assert_int_equal(frames, 5);
    assert_true(r->release_s >= t0 && r->release_s <= lcac_fed_monotonic_s());
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup_teardown(frames_in_order_to_the_end, fixture_up, fixture_down),
        cmocka_unit_test_setup_teardown(visual_period_and_a_later_first, fixture_up, fixture_down),
        cmocka_unit_test_setup_teardown(a_stop_ends_the_frames_a_failure_too, fixture_up,
                                        fixture_down),
        cmocka_unit_test_setup_teardown(a_frame_of_its_own, fixture_up, fixture_down),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
