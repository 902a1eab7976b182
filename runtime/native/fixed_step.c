/* tmdyn: the fixed-step time loop (Zhai, RK4) of a compiled model, in compiled code.
 *
 * runtime/integrate.py drives it. One call advances `count` output samples of `steps_per_sample`
 * steps each: per sample, the model's generated `sample_<method>` (the sample's first step and its
 * row [t; q; q_dot; y] of the state it starts from), then `steps_per_sample - 1` calls of
 * `step_<method>`. Both are CasADi functions of (carry, dt, parameters) generated from
 * symbolic/integrators.py, called through their C entry points; this loop only passes the carry
 * from one call to the next. So a sample costs one evaluation of the outputs whatever the
 * number of steps it spans, and Python is called once per block of samples.
 *
 * It stops after the first row whose states are not finite (the caller reports the divergence with
 * the rows so far) and when a model call fails.
 *
 * Deterministic: no threads; the same inputs give the same bits as the generated chunk functions
 * (the same generated steps in the same order).
 */
#include <stddef.h>
#include <string.h>

typedef long long tmdyn_int;  /* CasADi's casadi_int; runtime/native_calls.py checks the model's size */
typedef int (*tmdyn_casadi_function)(const double **arg, double **res, tmdyn_int *iw, double *w, int mem);

/* return codes, shared with runtime/integrate.py */
enum { DONE = 0, NOT_FINITE = 1, MODEL_FAILED = 2 };

static int all_finite(const double *x, int m) {
  double sum = 0.0;
  for (int i = 0; i < m; ++i) sum += x[i] * 0.0;  /* 0 unless some x is inf or nan */
  return sum == 0.0;
}

/* One step of `f` from *carry into *spare, then the two swap: *carry points at the new carry. */
static int advance_one(tmdyn_casadi_function f, const double **arg, double **res, tmdyn_int *iw, double *w,
                       const double *dt, const double *parameters, double **carry, double **spare, double *row) {
  arg[0] = *carry;
  arg[1] = dt;
  arg[2] = parameters;
  res[0] = *spare;
  res[1] = row;
  if (f(arg, res, iw, w, 0)) return MODEL_FAILED;
  double *done = *carry;
  *carry = *spare;
  *spare = done;
  return DONE;
}

/* Advance `count` samples from `carry` (carry_size doubles, updated in place to the carry after the
 * last sample's steps), writing sample s's row (row_size doubles: t, then the 2n = state_size states
 * and rates, then the outputs) at rows + s * row_size. `spare`: carry_size doubles of scratch.
 * `arg`, `res`, `iw`, `w`: work arrays at least as large as both functions need.
 * *written: the rows written. */
int tmdyn_fixed_step_advance(tmdyn_casadi_function sample, tmdyn_casadi_function step,
                             const double **arg, double **res, tmdyn_int *iw, double *w,
                             int carry_size, int row_size, int state_size, double dt, const double *parameters,
                             int steps_per_sample, int count, double *carry, double *spare, double *rows,
                             int *written) {
  double *current = carry, *other = spare;
  int status = DONE;
  *written = 0;
  for (int s = 0; s < count && status == DONE; ++s) {
    double *row = rows + (size_t)s * (size_t)row_size;
    status = advance_one(sample, arg, res, iw, w, &dt, parameters, &current, &other, row);
    if (status != DONE) break;
    *written = s + 1;
    if (!all_finite(row + 1, state_size)) {
      status = NOT_FINITE;
      break;
    }
    for (int j = 1; j < steps_per_sample && status == DONE; ++j)
      status = advance_one(step, arg, res, iw, w, &dt, parameters, &current, &other, NULL);
  }
  if (current != carry) memcpy(carry, current, (size_t)carry_size * sizeof(double));
  return status;
}
