#pragma once

// The few OpenGL 3.3 core functions the viewer uses, loaded through GLFW: no loader library needed.
#include <GL/glcorearb.h>

#include <type_traits>

namespace viewer {

struct Gl {
    PFNGLCLEARCOLORPROC ClearColor;
    PFNGLCLEARPROC Clear;
    PFNGLVIEWPORTPROC Viewport;
    PFNGLENABLEPROC Enable;
    PFNGLBLENDFUNCPROC BlendFunc;
    PFNGLLINEWIDTHPROC LineWidth;
    PFNGLREADPIXELSPROC ReadPixels;
    PFNGLCREATESHADERPROC CreateShader;
    PFNGLSHADERSOURCEPROC ShaderSource;
    PFNGLCOMPILESHADERPROC CompileShader;
    PFNGLGETSHADERIVPROC GetShaderiv;
    PFNGLGETSHADERINFOLOGPROC GetShaderInfoLog;
    PFNGLCREATEPROGRAMPROC CreateProgram;
    PFNGLATTACHSHADERPROC AttachShader;
    PFNGLLINKPROGRAMPROC LinkProgram;
    PFNGLGETPROGRAMIVPROC GetProgramiv;
    PFNGLUSEPROGRAMPROC UseProgram;
    PFNGLGETUNIFORMLOCATIONPROC GetUniformLocation;
    PFNGLUNIFORM4FPROC Uniform4f;
    PFNGLGENVERTEXARRAYSPROC GenVertexArrays;
    PFNGLBINDVERTEXARRAYPROC BindVertexArray;
    PFNGLGENBUFFERSPROC GenBuffers;
    PFNGLBINDBUFFERPROC BindBuffer;
    PFNGLBUFFERDATAPROC BufferData;
    PFNGLBUFFERSUBDATAPROC BufferSubData;
    PFNGLENABLEVERTEXATTRIBARRAYPROC EnableVertexAttribArray;
    PFNGLVERTEXATTRIBPOINTERPROC VertexAttribPointer;
    PFNGLDRAWARRAYSPROC DrawArrays;
    PFNGLDRAWELEMENTSPROC DrawElements;
    PFNGLGENTEXTURESPROC GenTextures;
    PFNGLBINDTEXTUREPROC BindTexture;
    PFNGLTEXIMAGE2DPROC TexImage2D;
    PFNGLTEXPARAMETERIPROC TexParameteri;
    PFNGLACTIVETEXTUREPROC ActiveTexture;
    PFNGLUNIFORM1IPROC Uniform1i;
};

// Loads every function with `get` (glfwGetProcAddress); false when one is missing.
template <class GetProc>
bool load_gl(Gl& gl, GetProc get)
{
    bool ok = true;
    const auto load = [&](auto& fn, const char* name) {
        fn = reinterpret_cast<std::remove_reference_t<decltype(fn)>>(get(name));
        ok = ok && fn != nullptr;
    };
    load(gl.ClearColor, "glClearColor");
    load(gl.Clear, "glClear");
    load(gl.Viewport, "glViewport");
    load(gl.Enable, "glEnable");
    load(gl.BlendFunc, "glBlendFunc");
    load(gl.LineWidth, "glLineWidth");
    load(gl.ReadPixels, "glReadPixels");
    load(gl.CreateShader, "glCreateShader");
    load(gl.ShaderSource, "glShaderSource");
    load(gl.CompileShader, "glCompileShader");
    load(gl.GetShaderiv, "glGetShaderiv");
    load(gl.GetShaderInfoLog, "glGetShaderInfoLog");
    load(gl.CreateProgram, "glCreateProgram");
    load(gl.AttachShader, "glAttachShader");
    load(gl.LinkProgram, "glLinkProgram");
    load(gl.GetProgramiv, "glGetProgramiv");
    load(gl.UseProgram, "glUseProgram");
    load(gl.GetUniformLocation, "glGetUniformLocation");
    load(gl.Uniform4f, "glUniform4f");
    load(gl.GenVertexArrays, "glGenVertexArrays");
    load(gl.BindVertexArray, "glBindVertexArray");
    load(gl.GenBuffers, "glGenBuffers");
    load(gl.BindBuffer, "glBindBuffer");
    load(gl.BufferData, "glBufferData");
    load(gl.BufferSubData, "glBufferSubData");
    load(gl.EnableVertexAttribArray, "glEnableVertexAttribArray");
    load(gl.VertexAttribPointer, "glVertexAttribPointer");
    load(gl.DrawArrays, "glDrawArrays");
    load(gl.DrawElements, "glDrawElements");
    load(gl.GenTextures, "glGenTextures");
    load(gl.BindTexture, "glBindTexture");
    load(gl.TexImage2D, "glTexImage2D");
    load(gl.TexParameteri, "glTexParameteri");
    load(gl.ActiveTexture, "glActiveTexture");
    load(gl.Uniform1i, "glUniform1i");
    return ok;
}

} // namespace viewer
