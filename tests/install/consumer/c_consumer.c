/* A C program using the installed C ABI (steepwalk::steepwalk, include/steepwalk/steepwalk.h): create a controller
 * with the built-in defaults, check the version, that sw_step says SW_ERR_NOT_READY before a terrain, and that a
 * flat terrain is accepted. */
#include <steepwalk/steepwalk.h>

#include <stdio.h>
#include <string.h>

int main(void) {
  char error[256];
  sw_controller* c = sw_create(NULL, error, sizeof error);
  if (!c) {
    fprintf(stderr, "sw_create: %s\n", error);
    return 1;
  }
  sw_sensors s;
  memset(&s, 0, sizeof s);
  s.base_quat_wxyz[0] = 1.0;
  sw_command cmd;
  const int32_t before = sw_step(c, &s, &cmd);
  sw_terrain t;
  memset(&t, 0, sizeof t);
  for (int leg = 0; leg < 4; ++leg) t.normal_W[leg][2] = 1.0;
  t.mu = 0.5;
  const int32_t terrain = sw_set_terrain(c, &t);
  sw_destroy(c);
  printf("ABI %d, before terrain: %s, terrain: %s\n", (int)sw_abi_version(), sw_status_name(before),
         sw_status_name(terrain));
  return sw_abi_version() == SW_ABI_VERSION && before == SW_ERR_NOT_READY && terrain == SW_OK ? 0 : 1;
}
