/* tmdyn: Dormand-Prince 5(4) with error control and dense output, in compiled code.
 *
 * The adaptive counterpart of the generated fixed-step chunks (runtime/adaptive.py drives it).
 * One call advances the first-order system y = [q; q_dot], y' = [q_dot; acceleration(q, q_dot, t, p)]
 * through a block of output times, calling the model's compiled CasADi functions `acceleration`
 * and `outputs` through their C entry points, and writes one sample row [t; q; q_dot; outputs]
 * per output time.
 *
 * Method: the 7-stage, FSAL pair of Dormand & Prince (J. Comput. Appl. Math. 6, 1980), the
 * 5th-order solution propagated; Hairer, Norsett & Wanner, Solving ODEs I (2nd ed., 1993),
 * Table II.5.2. Error norm and step control of Sec. II.4: err = rms_i(e_i / (atol_i + rtol_i max(|y0_i|,
 * |y1_i|))), accept when err <= 1, new step h * min(10, max(0.2, 0.9 err^(-1/5))), no growth right
 * after a rejection. Starting step: the algorithm of Sec. II.4 ("Starting Step Size").
 * Samples between steps: the 4th-order continuous extension of the same pair (Sec. II.6, the
 * coefficients of Hairer's DOPRI5 dense output); a sample at a step's end is that step's solution.
 *
 * Deterministic: no threads, no data-dependent reassociation; the same inputs give the same bits.
 */
#include <math.h>
#include <stddef.h>

typedef long long tmdyn_int;  /* CasADi's casadi_int; runtime/adaptive.py checks the model's size */
typedef int (*tmdyn_casadi_function)(const double **arg, double **res, tmdyn_int *iw, double *w, int mem);

/* carry layout (doubles), shared with runtime/adaptive.py */
enum { C_TIME, C_STEP, C_RHS_CALLS, C_ACCEPTED, C_REJECTED, C_STEP_MIN, C_STEP_MAX, C_LAST_REJECTED,
       C_LAST_START, C_LAST_STEP, C_HEADER };
enum { CARRY_VECTORS = 7 };  /* y, f = y', and the last accepted step's continuous extension r1..r5 */
/* return codes */
enum { DONE = 0, STEP_TOO_SMALL = 1, MODEL_FAILED = 2, STEP_LIMIT = 3, NOT_FINITE_AT_START = 4 };

typedef struct {
  tmdyn_casadi_function acceleration, outputs;
  const double **arg;
  double **res;
  tmdyn_int *iw;
  double *w;
  int n;            /* degrees of freedom: y has 2n entries */
  int n_outputs;
  const double *parameters;
  const double *rtol;   /* 2n, >= 0 (0 for cyclic angles, whose size says nothing of their error) */
  const double *atol;   /* 2n, > 0 */
  double max_step;      /* s, > 0 */
  double t_bound;       /* s: no stage is evaluated beyond it */
} problem;

/* Butcher tableau (Hairer, Norsett & Wanner, Table II.5.2) */
static const double C2 = 1.0 / 5, C3 = 3.0 / 10, C4 = 4.0 / 5, C5 = 8.0 / 9;
static const double A21 = 1.0 / 5;
static const double A31 = 3.0 / 40, A32 = 9.0 / 40;
static const double A41 = 44.0 / 45, A42 = -56.0 / 15, A43 = 32.0 / 9;
static const double A51 = 19372.0 / 6561, A52 = -25360.0 / 2187, A53 = 64448.0 / 6561, A54 = -212.0 / 729;
static const double A61 = 9017.0 / 3168, A62 = -355.0 / 33, A63 = 46732.0 / 5247, A64 = 49.0 / 176,
                    A65 = -5103.0 / 18656;
static const double B1 = 35.0 / 384, B3 = 500.0 / 1113, B4 = 125.0 / 192, B5 = -2187.0 / 6784, B6 = 11.0 / 84;
/* b - b_hat: the local error estimate */
static const double E1 = 71.0 / 57600, E3 = -71.0 / 16695, E4 = 71.0 / 1920, E5 = -17253.0 / 339200,
                    E6 = 22.0 / 525, E7 = -1.0 / 40;
/* continuous extension (Hairer's DOPRI5, dense output) */
static const double D1 = -12715105075.0 / 11282082432.0, D3 = 87487479700.0 / 32700410799.0,
                    D4 = -10690763975.0 / 1880347072.0, D5 = 701980252875.0 / 199316789632.0,
                    D6 = -1453857185.0 / 822651844.0, D7 = 69997945.0 / 29380423.0;
static const double SAFETY = 0.9, MIN_FACTOR = 0.2, MAX_FACTOR = 10.0, ERROR_EXPONENT = -1.0 / 5;

/* f = [q_dot; acceleration(q, q_dot, t, p)] at y; returns nonzero if the model call failed */
static int rhs(const problem *pb, double t, const double *y, double *f) {
  const int n = pb->n;
  for (int i = 0; i < n; ++i) f[i] = y[n + i];
  pb->arg[0] = y;
  pb->arg[1] = y + n;
  pb->arg[2] = &t;
  pb->arg[3] = pb->parameters;
  pb->res[0] = f + n;
  return pb->acceleration(pb->arg, pb->res, pb->iw, pb->w, 0);
}

static int all_finite(const double *x, int m) {
  double sum = 0.0;
  for (int i = 0; i < m; ++i) sum += x[i] * 0.0;  /* 0 unless some x is inf or nan */
  return sum == 0.0;
}

/* rms of x / scale with scale_i = atol_i + rtol_i max(|a_i|, |b_i|) */
static double scaled_rms(const problem *pb, const double *x, const double *a, const double *b) {
  const int m = 2 * pb->n;
  double sum = 0.0;
  for (int i = 0; i < m; ++i) {
    double scale = pb->atol[i] + pb->rtol[i] * fmax(fabs(a[i]), fabs(b[i]));
    double r = x[i] / scale;
    sum += r * r;
  }
  return sqrt(sum / m);
}

/* Hairer, Norsett & Wanner I, Sec. II.4: h from the sizes of y0, f0 and a difference quotient of f */
static int starting_step(const problem *pb, double t, const double *y, const double *f, double *y1,
                         double *f1, double *h_out) {
  const int m = 2 * pb->n;
  double d0 = scaled_rms(pb, y, y, y), d1 = scaled_rms(pb, f, y, y);
  double h0 = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
  h0 = fmin(h0, fmin(pb->max_step, pb->t_bound - t));
  for (int i = 0; i < m; ++i) y1[i] = y[i] + h0 * f[i];
  if (rhs(pb, t + h0, y1, f1)) return MODEL_FAILED;
  for (int i = 0; i < m; ++i) y1[i] = f1[i] - f[i];
  double d2 = scaled_rms(pb, y1, y, y) / h0;
  double dmax = fmax(d1, d2);
  double h1 = dmax <= 1e-15 ? fmax(1e-6, 1e-3 * h0) : pow(0.01 / dmax, 1.0 / 5);
  *h_out = fmin(fmin(100 * h0, h1), pb->max_step);
  return DONE;  /* a d2 that is not finite drops out of fmax */
}

/* y(t0 + theta h) of the last accepted step from its continuous extension r1..r5 (Hairer, Norsett &
   Wanner I, Sec. II.6): r1 + theta (r2 + (1 - theta) (r3 + theta (r4 + (1 - theta) r5))) */
static void interpolate(const double *extension, int m, double theta, double *out) {
  const double *r1 = extension, *r2 = r1 + m, *r3 = r2 + m, *r4 = r3 + m, *r5 = r4 + m;
  const double theta1 = 1.0 - theta;
  for (int i = 0; i < m; ++i) out[i] = r1[i] + theta * (r2[i] + theta1 * (r3[i] + theta * (r4[i] + theta1 * r5[i])));
}

/* write sample row [t; y; outputs(y, t)] */
static int write_sample(const problem *pb, double t, const double *y, double *row) {
  const int m = 2 * pb->n;
  row[0] = t;
  for (int i = 0; i < m; ++i) row[1 + i] = y[i];
  if (pb->n_outputs == 0) return 0;
  pb->arg[0] = y;
  pb->arg[1] = y + pb->n;
  pb->arg[2] = &t;
  pb->arg[3] = pb->parameters;
  pb->res[0] = row + 1 + m;
  return pb->outputs(pb->arg, pb->res, pb->iw, pb->w, 0);
}

/* Advance from the carry's state through the output times sample_times[0..n_samples) (increasing,
 * each >= the start of the last accepted step, the last <= t_bound), writing sample rows of
 * 1 + 2n + n_outputs values to `samples` (one after the other). `carry`: C_HEADER values, then y (2n),
 * f = y'(t) (2n) and the last accepted step's continuous extension (5 x 2n), so that output times
 * the last call's final step passed are served from it; a step of 0 starts the run: f and the
 * starting step are computed here. `work`: 10 * 2n doubles;
 * on return its first 2n hold the last attempted step's error estimate. At most max_steps
 * accepted or rejected steps. Returns DONE or a failure code; *written: samples written. */
int tmdyn_dopri5_advance(tmdyn_casadi_function acceleration, tmdyn_casadi_function outputs,
                         const double **arg, double **res, tmdyn_int *iw, double *w,
                         int n, int n_outputs, const double *parameters,
                         const double *rtol, const double *atol, double max_step, double t_bound,
                         long long max_steps, double *carry, double *work,
                         const double *sample_times, int n_samples, double *samples, int *written) {
  problem pb = {acceleration, outputs, arg, res, iw, w, n, n_outputs, parameters, rtol, atol, max_step, t_bound};
  const int m = 2 * n, row_size = 1 + m + n_outputs;
  double *y = carry + C_HEADER, *k1 = y + m, *extension = k1 + m;
  double *error = work, *y1 = work + m, *k2 = work + 2 * m, *k3 = work + 3 * m, *k4 = work + 4 * m,
         *k5 = work + 5 * m, *k6 = work + 6 * m, *k7 = work + 7 * m, *stage = work + 8 * m,
         *dense = work + 9 * m;
  double t = carry[C_TIME], h = carry[C_STEP];
  int next = 0, status = DONE;
  long long steps = 0;
  *written = 0;

  if (h <= 0.0) {  /* start: f(t0, y0) and the starting step */
    if (rhs(&pb, t, y, k1)) return MODEL_FAILED;
    if (!all_finite(y, m) || !all_finite(k1, m)) return NOT_FINITE_AT_START;
    if (starting_step(&pb, t, y, k1, y1, k2, &h)) return MODEL_FAILED;
    carry[C_RHS_CALLS] += 2;
  }
  while (next < n_samples && sample_times[next] <= t) {  /* samples the last call's final step passed */
    double ts = sample_times[next];
    const double *at = y;
    if (ts < t) {
      interpolate(extension, m, (ts - carry[C_LAST_START]) / carry[C_LAST_STEP], dense);
      at = dense;
    }
    if (write_sample(&pb, ts, at, samples + (size_t)next * row_size)) return MODEL_FAILED;
    *written = ++next;
  }
  while (next < n_samples) {
    if (steps++ >= max_steps) { status = STEP_LIMIT; break; }
    h = fmin(h, pb.max_step);
    double remaining = t_bound - t;
    if (h >= remaining * (1.0 - 1e-9)) h = remaining;  /* no sliver of a step left before t_bound */
    if (h <= 10.0 * 2.220446049250313e-16 * fmax(fabs(t), remaining)) { status = STEP_TOO_SMALL; break; }
    /* stages 2..7 (k1 = f(t, y) is carried: first same as last) */
    for (int i = 0; i < m; ++i) stage[i] = y[i] + h * (A21 * k1[i]);
    if (rhs(&pb, t + C2 * h, stage, k2)) { status = MODEL_FAILED; break; }
    for (int i = 0; i < m; ++i) stage[i] = y[i] + h * (A31 * k1[i] + A32 * k2[i]);
    if (rhs(&pb, t + C3 * h, stage, k3)) { status = MODEL_FAILED; break; }
    for (int i = 0; i < m; ++i) stage[i] = y[i] + h * (A41 * k1[i] + A42 * k2[i] + A43 * k3[i]);
    if (rhs(&pb, t + C4 * h, stage, k4)) { status = MODEL_FAILED; break; }
    for (int i = 0; i < m; ++i) stage[i] = y[i] + h * (A51 * k1[i] + A52 * k2[i] + A53 * k3[i] + A54 * k4[i]);
    if (rhs(&pb, t + C5 * h, stage, k5)) { status = MODEL_FAILED; break; }
    for (int i = 0; i < m; ++i)
      stage[i] = y[i] + h * (A61 * k1[i] + A62 * k2[i] + A63 * k3[i] + A64 * k4[i] + A65 * k5[i]);
    double t_new = (h == remaining) ? t_bound : t + h;
    if (rhs(&pb, t_new, stage, k6)) { status = MODEL_FAILED; break; }
    for (int i = 0; i < m; ++i)
      y1[i] = y[i] + h * (B1 * k1[i] + B3 * k3[i] + B4 * k4[i] + B5 * k5[i] + B6 * k6[i]);
    if (rhs(&pb, t_new, y1, k7)) { status = MODEL_FAILED; break; }
    carry[C_RHS_CALLS] += 6;
    for (int i = 0; i < m; ++i)
      error[i] = h * (E1 * k1[i] + E3 * k3[i] + E4 * k4[i] + E5 * k5[i] + E6 * k6[i] + E7 * k7[i]);
    double err = scaled_rms(&pb, error, y, y1);
    /* a stage that is not finite (a step too long for a stiffening contact law, or a run blowing up)
       rejects the step at the largest cut: a blow-up ends as STEP_TOO_SMALL at its time */
    if (!(err <= INFINITY) || !all_finite(y1, m) || !all_finite(k7, m)) err = INFINITY;
    if (err > 1.0) {  /* rejected */
      double factor = isfinite(err) ? fmax(MIN_FACTOR, SAFETY * pow(err, ERROR_EXPONENT)) : MIN_FACTOR;
      h *= factor;
      carry[C_REJECTED] += 1;
      carry[C_LAST_REJECTED] = 1;
      continue;
    }
    /* accepted: the step's continuous extension, samples inside (t, t_new] from it, then move on */
    for (int i = 0; i < m; ++i) {
      double difference = y1[i] - y[i], slope_gap = h * k1[i] - difference;
      extension[i] = y[i];
      extension[m + i] = difference;
      extension[2 * m + i] = slope_gap;
      extension[3 * m + i] = difference - h * k7[i] - slope_gap;
      extension[4 * m + i] = h * (D1 * k1[i] + D3 * k3[i] + D4 * k4[i] + D5 * k5[i] + D6 * k6[i] + D7 * k7[i]);
    }
    carry[C_LAST_START] = t;
    carry[C_LAST_STEP] = h;
    while (next < n_samples && sample_times[next] <= t_new) {
      double ts = sample_times[next];
      const double *at = y1;
      if (ts < t_new) {
        interpolate(extension, m, (ts - t) / h, dense);
        at = dense;
      }
      if (write_sample(&pb, ts, at, samples + (size_t)next * row_size)) { status = MODEL_FAILED; break; }
      *written = ++next;
    }
    if (status != DONE) break;
    carry[C_STEP_MIN] = carry[C_ACCEPTED] > 0 ? fmin(carry[C_STEP_MIN], h) : h;
    carry[C_STEP_MAX] = carry[C_ACCEPTED] > 0 ? fmax(carry[C_STEP_MAX], h) : h;
    carry[C_ACCEPTED] += 1;
    double factor = err == 0.0 ? MAX_FACTOR : fmin(MAX_FACTOR, SAFETY * pow(err, ERROR_EXPONENT));
    if (carry[C_LAST_REJECTED] != 0.0) factor = fmin(1.0, factor);
    carry[C_LAST_REJECTED] = 0;
    t = t_new;
    for (int i = 0; i < m; ++i) { y[i] = y1[i]; k1[i] = k7[i]; }
    h *= factor;
  }
  carry[C_TIME] = t;
  carry[C_STEP] = h;
  return status;
}
