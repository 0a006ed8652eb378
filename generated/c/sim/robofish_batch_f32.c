/* GENERATED FILE - DO NOT EDIT.
 * Rendered from templates/c/robofish_batch.c.jinja by derivation/codegen/generate.py (robofish).
 *
 * robofish_batch_f32.c - the batch loop of the Python callables (float): one generated CasADi function over n
 * input rows, each argument and result either per row (stride = its length) or shared by every row (stride 0,
 * broadcasting), optionally split over n_threads POSIX threads (each with its own work arrays, given by the
 * caller). Host-side only (pthreads); the embedded C API does not use it. Returns 0, or the first nonzero
 * return of the generated function (the rows after it in that thread are not evaluated).
 * fn4, if not NULL, is a lane kernel of the same function (robofish_batch_lanes.c: rows begin..end-1 of a
 * multiple of 4, bit-identical to single calls of fn); each thread runs it on the largest multiple of 4 of
 * its rows and fn on the rest. Every out_base[j] must be a buffer (not NULL).
 */
#define _POSIX_C_SOURCE 200112L
#include <pthread.h>

typedef int (*robofish_batch_f32_fn)(const float **arg, float **res, int *iw, float *w, int mem);

typedef int (*robofish_batch_f32_fn4)(const float *const *in_base, const long *in_stride, float *const *out_base,
        const long *out_stride, long begin, long end);

typedef struct {
    robofish_batch_f32_fn fn;
    robofish_batch_f32_fn4 fn4;
    long begin, end;
    int n_in, n_out, sz_arg, sz_res;
    const float *const *in_base;
    const long *in_stride;
    float *const *out_base;
    const long *out_stride;
    int *iw;
    float *w;
    int status;
} robofish_batch_f32_job;

static void *robofish_batch_f32_run(void *p)
{
    robofish_batch_f32_job *job = (robofish_batch_f32_job *)p;
    const float *arg[job->sz_arg > 0 ? job->sz_arg : 1];
    float *res[job->sz_res > 0 ? job->sz_res : 1];
    long i;
    int j;
    for (j = 0; j < job->sz_arg; ++j) arg[j] = 0;
    for (j = 0; j < job->sz_res; ++j) res[j] = 0;
    job->status = 0;
    i = job->begin;
    if (job->fn4) {
        long end4 = job->begin + (job->end - job->begin) / 4 * 4;
        if (end4 > i && (job->status = job->fn4(job->in_base, job->in_stride, job->out_base, job->out_stride, i,
                                                 end4)) != 0)
            return 0;
        i = end4;
    }
    for (; i < job->end; ++i) {
        for (j = 0; j < job->n_in; ++j) arg[j] = job->in_base[j] + i * job->in_stride[j];
        for (j = 0; j < job->n_out; ++j) res[j] = job->out_base[j] + i * job->out_stride[j];
        if ((job->status = job->fn(arg, res, job->iw, job->w, 0)) != 0) break;
    }
    return 0;
}

int robofish_batch_f32(robofish_batch_f32_fn fn, robofish_batch_f32_fn4 fn4, long n, int n_in, const float *const *in_base,
        const long *in_stride, int n_out, float *const *out_base, const long *out_stride, int sz_arg, int sz_res,
        int *iw, long sz_iw, float *w, long sz_w, int n_threads)
{
    robofish_batch_f32_job jobs[64];
    pthread_t threads[64];
    int t, started = 0, status = 0;
    if (n_threads < 1) n_threads = 1;
    if (n_threads > 64) n_threads = 64;
    if ((long)n_threads > n) n_threads = n > 0 ? (int)n : 1;
    for (t = 0; t < n_threads; ++t) {
        robofish_batch_f32_job *job = &jobs[t];
        job->fn = fn;
        job->fn4 = fn4;
        job->begin = n * t / n_threads;
        job->end = n * (t + 1) / n_threads;
        job->n_in = n_in;
        job->n_out = n_out;
        job->sz_arg = sz_arg;
        job->sz_res = sz_res;
        job->in_base = in_base;
        job->in_stride = in_stride;
        job->out_base = out_base;
        job->out_stride = out_stride;
        job->iw = iw + t * sz_iw;
        job->w = w + t * sz_w;
    }
    for (t = 1; t < n_threads; ++t) {
        if (pthread_create(&threads[t], 0, robofish_batch_f32_run, &jobs[t]) != 0) break;
        started = t;
    }
    robofish_batch_f32_run(&jobs[0]);
    for (t = started + 1; t < n_threads; ++t) robofish_batch_f32_run(&jobs[t]); /* threads that could not start */
    for (t = 1; t <= started; ++t) pthread_join(threads[t], 0);
    for (t = 0; t < n_threads; ++t)
        if (jobs[t].status != 0) {
            status = jobs[t].status;
            break;
        }
    return status;
}
