/* fuzz_soccer_chain.h: the soccer chain (approachBall then dribbleBall, the ids shared at
 * the ball) that the seed writer and the sequence fuzzer both send. */
#ifndef FUZZ_SOCCER_CHAIN_H
#define FUZZ_SOCCER_CHAIN_H

#include <string.h>

#include "sr_internal/lcm_msgs.h"

__attribute__((unused)) static void fz_soccer_chain(srmsg_chain_t *c, int32_t seq,
                                                    int32_t epoch, int8_t mode)
{
    memset(c, 0, sizeof *c);
    c->seq = seq;
    c->epoch = epoch;
    c->mode = mode;
    c->n_actions = 2;
    const int32_t ia[8] = {1, 2, 3, 4, 11, 12, 13, 14}, id[8] = {11, 12, 13, 14, 21, 22, 23, 24};
    const double va[8] = {0, 0, 0, 0, 2, 0, 0, 0}, vd[8] = {2, 0, 0, 0, 4, 0, 0, 0};
    for (int a = 0; a < 2; ++a) {
        srmsg_action_t *ma = &c->actions[a];
        ma->type = a == 0 ? SRMSG_ACTION_T_ACTION_APPROACH_BALL : SRMSG_ACTION_T_ACTION_DRIBBLE_BALL;
        ma->n_params = 8;
        for (int i = 0; i < 8; ++i) {
            ma->param_id[i] = a == 0 ? ia[i] : id[i];
            ma->value[i] = a == 0 ? va[i] : vd[i];
            ma->lo[i] = 0.0;
            ma->hi[i] = 0.3;
        }
        /* approachBall's goal heading and speed free, dribbleBall's start ones likewise */
        const int fh = a == 0 ? 6 : 2, fv = a == 0 ? 7 : 3;
        ma->is_free[fh] = ma->is_free[fv] = 1;
        ma->lo[fh] = -3.14159;
        ma->hi[fh] = 3.14159;
    }
}

#endif /* FUZZ_SOCCER_CHAIN_H */
