/* sr/sr.h: the runtime core, everything but the LCM bridge. */
#ifndef SR_SR_H
#define SR_SR_H

#include "sr/status.h"
#include "sr/config.h"
#include "sr/clock.h"
#include "sr/log.h"
#include "sr/chain.h"
#include "sr/actions.h"
#include "sr/features.h"
#include "sr/model.h"
#include "sr/refine.h"
#include "sr/exec.h"
#include "sr/reach.h"
#include "sr/arm_exec.h"
#include "sr/plan.h"

#endif /* SR_SR_H */
