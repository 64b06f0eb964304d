/* sr_internal/lcm_msgs.h (the bridge, test_bridge, the fuzzer's seeds): the generated LCM
 * message headers the bridge uses. The LCM package is `srmsg`, so the generated C types
 * (srmsg_chain_t, ...) never clash with the core's (sr_chain_t, ...). */
#ifndef SR_BRIDGE_LCM_MSGS_H
#define SR_BRIDGE_LCM_MSGS_H

#include "srmsg_action_t.h"
#include "srmsg_arm_cmd_t.h"
#include "srmsg_arm_state_t.h"
#include "srmsg_chain_report_t.h"
#include "srmsg_chain_t.h"
#include "srmsg_cmd_t.h"
#include "srmsg_exec_event_t.h"
#include "srmsg_plan_request_t.h"
#include "srmsg_plan_t.h"
#include "srmsg_refine_report_t.h"
#include "srmsg_runtime_status_t.h"
#include "srmsg_state_t.h"

#endif /* SR_BRIDGE_LCM_MSGS_H */
