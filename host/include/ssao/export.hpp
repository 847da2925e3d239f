#pragma once
// What a shared libssao exports. The library is compiled with hidden visibility
// (-fvisibility=hidden): the declarations of the public headers, each between
// SSAO_PUBLIC_BEGIN and SSAO_PUBLIC_END (after its #includes), are the only symbols it exports.
#if defined(__GNUC__)
#define SSAO_PUBLIC_BEGIN _Pragma("GCC visibility push(default)")
#define SSAO_PUBLIC_END _Pragma("GCC visibility pop")
#else
#define SSAO_PUBLIC_BEGIN
#define SSAO_PUBLIC_END
#endif
