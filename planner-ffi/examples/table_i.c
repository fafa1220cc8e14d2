/* Plans the paper's Table I mission (5/9 and 3/7) through the C interface, then a mission
 * with a moving start and a rotor fault, samples the trajectory and prints it; shows an error.
 * Build: cc -Wall -Wextra -Werror -I planner-ffi/include planner-ffi/examples/table_i.c \
 *        target/release/libplanner_ffi.a -lm -lpthread -ldl -o table_i */
#include <stdio.h>
#include "quadplan.h"

static int plan_and_print(const struct qp_mission *m, const char *name) {
    struct qp_plan plan;
    int status = qp_plan(m, &plan);
    if (status != QP_OK) {
        printf("%s: error %d (%s): %s\n", name, status, qp_status_message(status),
               plan.error.message);
        return status;
    }
    printf("%s: tf %.12f s, energy %.6f, binding rotor %d %s at t = %.6f s\n", name, plan.tf,
           plan.energy, plan.binding.rotor + 1,
           plan.binding.side == QP_SIDE_UPPER ? "upper" : "lower", plan.binding.time);
    for (int i = 0; i < 4; i++) {
        printf("  rotor %d thrust in [%.6f, %.6f]\n", i + 1, plan.extrema[i].min,
               plan.extrema[i].max);
    }
    printf("  t        x          y          z          thrust1  thrust2  thrust3  thrust4\n");
    for (int k = 0; k <= 4; k++) {
        struct qp_sample s;
        if (qp_plan_sample(&plan, plan.tf * k / 4.0, &s) != QP_OK) {
            return -100;
        }
        printf("  %-8.4f %-10.5f %-10.5f %-10.5f %-8.5f %-8.5f %-8.5f %-8.5f\n", s.t, s.x[0],
               s.y[0], s.z[0], s.thrust[0], s.thrust[1], s.thrust[2], s.thrust[3]);
    }
    return QP_OK;
}

int main(void) {
    struct qp_mission m;
    if (qp_mission_table_i(&m, QP_DEGREES_5_9) != QP_OK) return 1;
    if (plan_and_print(&m, "Table I 5/9") != QP_OK) return 1;
    if (qp_mission_table_i(&m, QP_DEGREES_3_7) != QP_OK) return 1;
    if (plan_and_print(&m, "Table I 3/7") != QP_OK) return 1;

    qp_mission_table_i(&m, QP_DEGREES_5_9);
    m.start.x[1] = 1.5;            /* moving start: 1.5 m/s along x */
    m.limits.loss[3] = 0.25;       /* rotor 4 lost 25% (47) */
    if (plan_and_print(&m, "moving start, rotor 4 fault") != QP_OK) return 1;

    m.vehicle.mass = -2.0;         /* refused, with the field and the value */
    struct qp_plan plan;
    int status = qp_plan(&m, &plan);
    printf("bad mass: status %d, field %s, value %g: %s\n", status, plan.error.field,
           plan.error.value, plan.error.message);
    return status == QP_ERR_INVALID_INPUT ? 0 : 1;
}
