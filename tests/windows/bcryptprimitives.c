/* Test-only stand-in for Windows 10's bcryptprimitives.dll, which Wine 8 lacks.
 *
 * Rust's std for x86_64-pc-windows-gnu (Windows 10+) imports ProcessPrng from it to seed its
 * hash maps; on Windows 10 and 11 the system DLL is always there. The Wine test prefix of
 * tests/windows gets this file (built by packaging/src/win64.rs) in its system32; it is never
 * part of an FMU. ProcessPrng(buffer, length) fills the buffer from the system's preferred RNG
 * and always succeeds, as documented.
 */
#include <windows.h>
#include <bcrypt.h>

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T len)
{
    while (len > 0) {
        ULONG chunk = len > 0x40000000 ? 0x40000000 : (ULONG)len;
        if (BCryptGenRandom(NULL, data, chunk, BCRYPT_USE_SYSTEM_PREFERRED_RNG) != 0)
            return FALSE;
        data += chunk;
        len -= chunk;
    }
    return TRUE;
}
