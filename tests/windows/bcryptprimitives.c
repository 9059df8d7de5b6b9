/* Test-only stand-in for Windows' bcryptprimitives.dll, which wine 8 lacks. Rust's
 * standard library (>= 1.78) takes its random seeds from ProcessPrng there, so without
 * this no Rust DLL loads under wine 8 (error 126). Built into the test's own wine prefix
 * (target/wine-test/prefix) only, never packaged: Windows 10 and later have the real DLL. */
#include <windows.h>
#include <bcrypt.h>

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T length) {
    /* Same contract as the real one: fill the buffer, always succeed. */
    while (length > 0) {
        ULONG chunk = length > 0x40000000 ? 0x40000000 : (ULONG)length;
        if (BCryptGenRandom(NULL, data, chunk, BCRYPT_USE_SYSTEM_PREFERRED_RNG) != 0) return FALSE;
        data += chunk;
        length -= chunk;
    }
    return TRUE;
}
