/* A consumer written in C against the installed-style C ABI (include/steepwalk/steepwalk.h): HyQ standing in the
 * paper's 50° groove for 10 000 ticks (10 s at 1 kHz), fed with sensor frames of the model at the stand pose
 * (abi_groove_fixture writes them: joint angles, per-foot Jacobians and leg gravity torques). Measured torques are
 * the previous tick's command (ideal actuators). Asserted from the commanded torques, mapped back to foot forces
 * with the model (f_i = -J_i^-T (tau_i - g_i)): every tick SW_OK, the forces sum to the weight within 1 %, every
 * force inside its friction cone (mu = 0.5); then a base pose 2 cm lower and one 2 cm to the left (feet fixed) get
 * restoring commands (net force up, net force to the right).
 * Usage: abi_c_consumer FIXTURE_FILE [CONFIG_FILE]
 * Without CONFIG_FILE: the built-in defaults, whose cones are the paper's pyramids (eq. 8, circumscribed, t1 along
 * the walking direction +x projected on the wall): checked against those. With CONFIG_FILE (friction_pyramid:
 * inscribed): checked against the true circular cone |f_t| <= mu f_n. */
#include <steepwalk/steepwalk.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct pose {
  double q[12];
  double J[4][3][3]; /* d p_contact / d q_leg in W (R = I), row-major */
  double g[4][3];    /* leg gravity torques */
} pose;

static double mass, mu, normal[4][3];
static pose poses[3];
static int failures = 0;

#define CHECK(cond, ...)                                          \
  do {                                                            \
    if (!(cond)) {                                                \
      if (failures < 20) {                                        \
        fprintf(stderr, "%s:%d: check failed: %s: ", __FILE__, __LINE__, #cond); \
        fprintf(stderr, __VA_ARGS__);                             \
        fputc('\n', stderr);                                      \
      }                                                           \
      ++failures;                                                 \
    }                                                             \
  } while (0)

static int read_doubles(FILE* f, double* v, int n) {
  for (int i = 0; i < n; ++i)
    if (fscanf(f, "%lf", &v[i]) != 1) return 0;
  return 1;
}

static int read_fixture(const char* path) {
  FILE* f = fopen(path, "r");
  if (!f) return 0;
  int ok = read_doubles(f, &mass, 1) && read_doubles(f, &mu, 1) && read_doubles(f, &normal[0][0], 12);
  for (int p = 0; ok && p < 3; ++p) {
    ok = read_doubles(f, poses[p].q, 12);
    for (int leg = 0; ok && leg < 4; ++leg)
      ok = read_doubles(f, &poses[p].J[leg][0][0], 9) && read_doubles(f, poses[p].g[leg], 3);
  }
  fclose(f);
  return ok;
}

/* Solves A^T x = b for a 3x3 A by Cramer's rule. */
static void solve_transposed(const double A[3][3], const double b[3], double x[3]) {
  double M[3][3];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) M[r][c] = A[c][r];
  const double det = M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) -
                     M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0]) +
                     M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0]);
  for (int k = 0; k < 3; ++k) {
    double Mk[3][3];
    memcpy(Mk, M, sizeof Mk);
    for (int r = 0; r < 3; ++r) Mk[r][k] = b[r];
    x[k] = (Mk[0][0] * (Mk[1][1] * Mk[2][2] - Mk[1][2] * Mk[2][1]) -
            Mk[0][1] * (Mk[1][0] * Mk[2][2] - Mk[1][2] * Mk[2][0]) +
            Mk[0][2] * (Mk[1][0] * Mk[2][1] - Mk[1][1] * Mk[2][0])) / det;
  }
}

/* Foot forces (ground on foot, W) that the torques tau apply at pose p: tau_i = g_i - J_i^T f_i. */
static void forces(const pose* p, const double tau[12], double f[4][3]) {
  for (int leg = 0; leg < 4; ++leg) {
    double b[3], x[3];
    for (int j = 0; j < 3; ++j) b[j] = tau[3 * leg + j] - p->g[leg][j];
    solve_transposed((const double(*)[3])p->J[leg], b, x);
    for (int j = 0; j < 3; ++j) f[leg][j] = -x[j];
  }
}

static void frame(const pose* p, const double tau[12], double t, sw_sensors* s) {
  memset(s, 0, sizeof *s);
  s->time_s = t;
  for (int j = 0; j < 12; ++j) {
    s->q_rad[j] = p->q[j];
    s->tau_Nm[j] = tau[j];
  }
  s->base_quat_wxyz[0] = 1.0;
  s->base_acc_B[2] = 9.81; /* standing still: the specific force is -g */
}

static void net_force(double f[4][3], double sum[3]) {
  sum[0] = sum[1] = sum[2] = 0.0;
  for (int leg = 0; leg < 4; ++leg)
    for (int i = 0; i < 3; ++i) sum[i] += f[leg][i];
}

int main(int argc, char** argv) {
  if ((argc != 2 && argc != 3) || !read_fixture(argv[1])) {
    fprintf(stderr, "usage: %s FIXTURE_FILE [CONFIG_FILE] (fixture as written by abi_groove_fixture)\n", argv[0]);
    return 2;
  }
  const char* config = argc == 3 ? argv[2] : NULL;
  const int circular = config != NULL;
  const double weight = mass * 9.81;
  CHECK(sw_abi_version() == SW_ABI_VERSION, "version %d", (int)sw_abi_version());
  char error[256];
  sw_controller* c = sw_create(config, error, sizeof error);
  if (!c) {
    fprintf(stderr, "sw_create failed: %s\n", error);
    return 1;
  }

  /* Measured torques of the first frame: the stand's own, each foot carrying a quarter of the weight vertically. */
  double tau[12];
  for (int leg = 0; leg < 4; ++leg)
    for (int j = 0; j < 3; ++j) tau[3 * leg + j] = poses[0].g[leg][j] - poses[0].J[leg][2][j] * weight / 4.0;

  sw_sensors s;
  sw_command cmd;
  frame(&poses[0], tau, 0.0, &s);
  CHECK(sw_step(c, &s, &cmd) == SW_ERR_NOT_READY, "sw_step before sw_set_terrain");

  sw_terrain terrain;
  memcpy(terrain.normal_W, normal, sizeof normal);
  terrain.mu = mu;
  CHECK(sw_set_terrain(c, &terrain) == SW_OK, "sw_set_terrain");

  double worst_sum = 0.0, worst_cone = -1e300;
  long t = 1;
  for (int k = 0; k < 10000; ++k, ++t) {
    frame(&poses[0], tau, 1e-3 * (double)t, &s);
    const int32_t st = sw_step(c, &s, &cmd);
    CHECK(st == SW_OK, "tick %d: status %s, faults 0x%x", k, sw_status_name(st), (unsigned)cmd.faults);
    CHECK(cmd.phase == SW_PHASE_STAND && cmd.swing_leg == -1, "tick %d: phase %d, swing %d", k, cmd.phase,
          cmd.swing_leg);
    double f[4][3], sum[3];
    forces(&poses[0], cmd.tau_Nm, f);
    net_force(f, sum);
    const double err = sqrt(sum[0] * sum[0] + sum[1] * sum[1] + (sum[2] - weight) * (sum[2] - weight));
    if (err > worst_sum) worst_sum = err;
    CHECK(err <= 0.01 * weight, "tick %d: net force (%g, %g, %g) vs weight %g", k, sum[0], sum[1], sum[2], weight);
    for (int leg = 0; leg < 4; ++leg) {
      const double* n = normal[leg];
      const double fn = f[leg][0] * n[0] + f[leg][1] * n[1] + f[leg][2] * n[2];
      double excess; /* > 0: outside the cone */
      if (circular) {
        double ft2 = 0.0;
        for (int i = 0; i < 3; ++i) {
          const double ti = f[leg][i] - fn * n[i];
          ft2 += ti * ti;
        }
        excess = sqrt(ft2) - mu * fn;
      } else {
        /* t1 = +x projected on the wall, t2 = n x t1 (eq. 7-8) */
        double t1[3] = {1.0 - n[0] * n[0], -n[0] * n[1], -n[0] * n[2]};
        const double l = sqrt(t1[0] * t1[0] + t1[1] * t1[1] + t1[2] * t1[2]);
        for (int i = 0; i < 3; ++i) t1[i] /= l;
        const double t2[3] = {n[1] * t1[2] - n[2] * t1[1], n[2] * t1[0] - n[0] * t1[2], n[0] * t1[1] - n[1] * t1[0]};
        const double a = fabs(f[leg][0] * t1[0] + f[leg][1] * t1[1] + f[leg][2] * t1[2]);
        const double b = fabs(f[leg][0] * t2[0] + f[leg][1] * t2[1] + f[leg][2] * t2[2]);
        excess = (a > b ? a : b) - mu * fn;
      }
      if (excess > worst_cone) worst_cone = excess;
      /* 1e-9 of the force scale: the QP's certificate tolerance */
      CHECK(fn > 0.0 && excess <= 1e-9 * weight, "tick %d leg %d: f_n %g, excess %g, mu %g", k, leg, fn, excess, mu);
    }
    for (int j = 0; j < 12; ++j) tau[j] = cmd.tau_Nm[j];
  }
  printf("10000 ticks standing in the 50 deg groove (%s): worst |sum f - m g| = %.3g N (%.3g %% of the weight), "
         "worst %s excess %.3g N (<= 0: inside)\n",
         config ? config : "built-in defaults", worst_sum, 100.0 * worst_sum / weight,
         circular ? "circular-cone" : "pyramid", worst_cone);

  /* Perturbed base poses: after 0.5 s the estimate has followed the legs; the net force restores. */
  for (int p = 1; p < 3; ++p) {
    double mean[3] = {0.0, 0.0, 0.0};
    for (int k = 0; k < 1000; ++k, ++t) {
      frame(&poses[p], tau, 1e-3 * (double)t, &s);
      const int32_t st = sw_step(c, &s, &cmd);
      CHECK(st == SW_OK, "perturbation %d tick %d: status %s, faults 0x%x", p, k, sw_status_name(st),
            (unsigned)cmd.faults);
      for (int j = 0; j < 12; ++j) tau[j] = cmd.tau_Nm[j];
      if (k >= 500) {
        double f[4][3], sum[3];
        forces(&poses[p], cmd.tau_Nm, f);
        net_force(f, sum);
        for (int i = 0; i < 3; ++i) mean[i] += sum[i] / 500.0;
      }
    }
    printf("base %s: mean net force (%.2f, %.2f, %.2f) N, weight %.2f N\n", p == 1 ? "2 cm lower" : "2 cm left",
           mean[0], mean[1], mean[2], weight);
    /* K_pcom (Table 1: z 500 N/m, y 1000 N/m) times 2 cm: 10 N up, 20 N to the right; half of it at least. */
    if (p == 1) CHECK(mean[2] - weight > 5.0, "lowered base: net vertical force %g - weight %g", mean[2], weight);
    if (p == 2) CHECK(mean[1] < -10.0, "base moved left: net lateral force %g", mean[1]);
    /* back to the nominal pose before the next perturbation */
    for (int k = 0; k < 1000; ++k, ++t) {
      frame(&poses[0], tau, 1e-3 * (double)t, &s);
      CHECK(sw_step(c, &s, &cmd) == SW_OK, "recovery tick %d", k);
      for (int j = 0; j < 12; ++j) tau[j] = cmd.tau_Nm[j];
    }
  }

  sw_counters n;
  CHECK(sw_get_counters(c, &n) == SW_OK, "sw_get_counters");
  CHECK(n.steps == (uint64_t)t, "steps %llu vs %ld calls", (unsigned long long)n.steps, t);
  CHECK(n.status_ok == (uint64_t)(t - 1) && n.status_not_ready == 1, "ok %llu, not ready %llu",
        (unsigned long long)n.status_ok, (unsigned long long)n.status_not_ready);
  sw_destroy(c);
  if (failures) {
    fprintf(stderr, "%d check(s) failed\n", failures);
    return 1;
  }
  printf("all checks passed\n");
  return 0;
}
