/* Not a test program: an object that references each kind of symbol the core must not
 * (runtime/runtime.mk, check-runtime-heap), compiled with glibc's fortification so printf
 * becomes __printf_chk. The check must find every one of them here, or its list misses one. */
#include <assert.h>
#include <setjmp.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

static jmp_buf env;

void forbidden_probe(int how);
void forbidden_probe(int how)
{
    assert(how != 42);
    if (how == 1)
        printf("%d\n", how);
    if (how == 2)
        _exit(how);
    if (how == 3)
        _Exit(how);
    if (how == 4 && setjmp(env) == 0)
        longjmp(env, 1);
    if (how == 5)
        abort();
    if (how == 6)
        exit(how);
    if (how == 7) {
        char buf[8];
        snprintf(buf, sizeof buf, "%d", how);
        fprintf(stderr, "%s\n", buf);
    }
    if (how == 8) {
        void *volatile p = malloc(8);
        free(p);
    }
}
