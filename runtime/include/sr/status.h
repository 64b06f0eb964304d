/* sr/status.h: the status codes of every fallible runtime call.
 *
 * One X-macro list makes both the enum and sr_status_str(), so they cannot drift.
 * SR_OK is 0, errors are negative, non-error outcomes positive. Codes are stable: they go
 * over LCM (exec_event_t.status, runtime_status_t.last_status) and into logs; append, never
 * renumber. */
#ifndef SR_STATUS_H
#define SR_STATUS_H

#ifdef __cplusplus
extern "C" {
#endif

/* X(name, value, description) */
#define SR_STATUS_LIST(X)                                                                  \
    X(SR_OK,              0,  "ok")                                                        \
    X(SR_DONE,            1,  "post-condition holds / chain complete")                    \
    X(SR_IDLE,            2,  "no chain to run: commanding zero speed")                   \
    X(SR_E_ARG,          -1,  "invalid argument (null pointer or out-of-range index)")     \
    X(SR_E_CONFIG,       -2,  "invalid configuration")                                     \
    X(SR_E_LIFECYCLE,    -3,  "call out of order (not initialised, no chain loaded)")      \
    X(SR_E_CAPACITY,     -4,  "a compile-time capacity is exceeded")                       \
    X(SR_E_ACTION_TYPE,  -5,  "unknown action type, or one of another domain")            \
    X(SR_E_PARAM_COUNT,  -6,  "wrong number of parameters for the action type")            \
    X(SR_E_NOT_FINITE,   -7,  "a value is NaN or infinite")                                \
    X(SR_E_RANGE,        -8,  "a free parameter has lo > hi")                               \
    X(SR_E_RANGE_EMPTY,  -9,  "the ranges of one shared parameter id do not intersect")    \
    X(SR_E_OUT_OF_RANGE, -10, "a bound value lies outside the range of its shared id")     \
    X(SR_E_CONFLICT,     -11, "one shared parameter id is bound to two different values")  \
    X(SR_E_PARAM_ID,     -12, "a parameter id is negative")                                \
    X(SR_E_MODE,         -13, "unknown fill mode")                                         \
    X(SR_E_TIMEOUT,      -14, "the action did not reach its post-condition in time")       \
    X(SR_E_BALL_LOST,    -15, "the ball left the dribbler during dribbleBall")             \
    X(SR_E_DECODE,       -16, "a message failed to decode (truncated, wrong type)")        \
    X(SR_E_IO,           -17, "transport error")                                           \
    X(SR_E_NO_MODEL,     -18, "no action model for this action type: run make models")  \
    X(SR_E_PLAN_DOMAIN,  -19, "plan for an unknown domain or binding-table ABI")           \
    X(SR_E_PLAN_OPERATOR, -20, "plan step with an operator the binding table does not know") \
    X(SR_E_PLAN_ARITY,   -21, "plan step with the wrong number of arguments")              \
    X(SR_E_PLAN_SYMBOL,  -22, "plan argument names an unknown symbol or one of the wrong type") \
    X(SR_E_PLAN_LINK,    -23, "causal link that the binding table or the step order rejects") \
    X(SR_E_NO_CONTROLLER, -24, "plan operator without a controller in this runtime") \
    X(SR_E_UNREACHABLE,  -25, "the point is out of the arm's reach (off its sphere)")      \
    X(SR_E_JOINT_LIMIT,  -26, "the solution lies outside the joint limits")               \
    X(SR_E_SINGULAR,     -27, "singular pose: the Jacobian has (nearly) lost rank")  \
    X(SR_E_RAMP_INFEASIBLE, -28, "no ramp profile reaches the way-point at its velocity, or the joints cannot arrive together") \
    X(SR_E_LIMIT,        -29, "a speed or acceleration beyond the robot's limit")             \
    X(SR_E_DOMAIN,       -30, "a state of another domain (state_t.domain)")                 \
    X(SR_E_TICK,         -31, "a state with a negative tick")                               \
    X(SR_E_TIME_BACK,    -32, "a state older than the last accepted one of its epoch (utime went back)") \
    X(SR_E_BALL_TOO_CLOSE, -33, "approachBall: the ball starts in the dribbler off phig or vtrag; turning there would push it away") \
    X(SR_E_ROBOT,        -34, "a state or an action model of another soccer robot than the runtime's (state_t.robot, sr_model_t.robot)")

#define SR_STATUS_ENUM_(name, value, text) name = (value),
typedef enum { SR_STATUS_LIST(SR_STATUS_ENUM_) } sr_status;
#undef SR_STATUS_ENUM_

/* A static string for any value, "SR_NAME: description"; "unknown status" outside the list. */
const char *sr_status_str(int status);

/* The symbol alone, e.g. "SR_E_RANGE_EMPTY"; "SR_UNKNOWN" outside the list. */
const char *sr_status_name(int status);

/* True for the error codes (negative values). */
#define SR_FAILED(s) ((s) < 0)

#ifdef __cplusplus
}
#endif
#endif /* SR_STATUS_H */
