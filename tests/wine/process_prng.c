/* A stand-in bcryptprimitives.dll for running the Windows test binaries under Wine older
 * than 8.13, which lacks the DLL. Rust's standard library (1.78 and later) draws its random
 * seeds from bcryptprimitives!ProcessPrng; Windows 10 and later ship it, so this file is a
 * test-only shim and never goes into an FMU. It forwards to BCryptGenRandom, which every
 * Wine has. Built by scripts/wine-run.sh. */
#include <windows.h>
#include <bcrypt.h>

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T length)
{
    while (length > 0) {
        ULONG chunk = length > 0x40000000 ? 0x40000000 : (ULONG)length;
        if (!BCRYPT_SUCCESS(BCryptGenRandom(NULL, data, chunk, BCRYPT_USE_SYSTEM_PREFERRED_RNG)))
            return FALSE;
        data += chunk;
        length -= chunk;
    }
    return TRUE;
}
