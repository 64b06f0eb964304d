/* Action type -> generated model (sr/model.h). Validation happens here, once at init, so
 * the per-prediction path only looks up a slot. */
#include "sr/model.h"

#include <stddef.h>

static void clear(sr_model_registry_t *r)
{
    for (int32_t t = 0; t < SR_MODEL_MAX_TYPES; ++t)
        r->by_type[t] = NULL;
    r->n_models = 0;
    r->robot = 0;
}

sr_status sr_model_registry_init(sr_model_registry_t *r, const sr_model_t *const *models,
                                 int32_t n)
{
    if (r == NULL)
        return SR_E_ARG;
    clear(r);
    if (n < 0 || (n > 0 && models == NULL))
        return SR_E_ARG;
    for (int32_t i = 0; i < n; ++i) {
        const sr_model_t *m = models[i];
        sr_status s = sr_model_validate(m);
        if (s != SR_OK) {
            clear(r);
            return s == SR_E_ARG ? SR_E_CONFIG : s;
        }
        if (m->action_type < 0 || m->action_type >= SR_MODEL_MAX_TYPES) {
            clear(r);
            return SR_E_CAPACITY;
        }
        if (r->by_type[m->action_type] != NULL) {
            clear(r);
            return SR_E_CONFIG;
        }
        if (m->robot != 0 && r->robot != 0 && m->robot != r->robot) {
            clear(r);
            return SR_E_ROBOT;
        }
        if (m->robot != 0)
            r->robot = m->robot;
        r->by_type[m->action_type] = m;
        ++r->n_models;
    }
    return SR_OK;
}

sr_status sr_model_find(const sr_model_registry_t *r, int32_t action_type,
                        const sr_model_t **m)
{
    if (r == NULL || m == NULL)
        return SR_E_ARG;
    if (action_type < 0 || action_type >= SR_MODEL_MAX_TYPES)
        return SR_E_ACTION_TYPE;
    if (r->by_type[action_type] == NULL)
        return SR_E_NO_MODEL; /* a known type not trained yet (`make models`) */
    *m = r->by_type[action_type];
    return SR_OK;
}

sr_status sr_model_predict(const sr_model_registry_t *r, int32_t action_type,
                           const double *params, int32_t n_params, sr_model_result_t *out)
{
    const sr_model_t *m = NULL;
    sr_status s = sr_model_find(r, action_type, &m);
    if (s != SR_OK)
        return s;
    return sr_model_predict_one(m, params, n_params, out);
}
