// The C interface from C++: Table I (5/9) planned and sampled at 1 s steps.
#include <cstdio>
#include "quadplan.h"

int main() {
    struct qp_mission m;
    struct qp_plan plan;
    if (qp_mission_table_i(&m, QP_DEGREES_5_9) != QP_OK || qp_plan(&m, &plan) != QP_OK) {
        std::printf("error: %s\n", plan.error.message);
        return 1;
    }
    std::printf("Table I 5/9 from C++: tf %.12f s\n", plan.tf);
    for (double t = 0.0; t < plan.tf; t += 1.0) {
        struct qp_sample s;
        qp_plan_sample(&plan, t, &s);
        std::printf("  t %.1f  z %.5f  thrust1 %.5f\n", s.t, s.z[0], s.thrust[0]);
    }
    return 0;
}
