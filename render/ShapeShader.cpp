#include "ShapeShader.h"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>

#include <cstddef>
#include <string>

#include "RenderError.h"

namespace hopperlab::render {

namespace {

const char* const kVertexSource = R"(#version 120
uniform vec2 u_viewport;
attribute vec2 a_position;
attribute vec4 a_color;
attribute vec2 a_local;
attribute vec4 a_shape;
varying vec4 v_color;
varying vec2 v_local;
varying vec4 v_shape;
void main() {
    v_color = a_color;
    v_local = a_local;
    v_shape = a_shape;
    gl_Position = vec4(2.0 * a_position.x / u_viewport.x - 1.0,
                       1.0 - 2.0 * a_position.y / u_viewport.y, 0.0, 1.0);
}
)";

// Signed distances in pixels (negative inside). The triangle is Inigo
// Quilez's exact equilateral-triangle distance, centroid at the origin.
const char* const kFragmentSource = R"(#version 120
uniform sampler2D u_atlas;
varying vec4 v_color;
varying vec2 v_local;
varying vec4 v_shape;
float triangleDistance(vec2 p, float halfSide) {
    const float k = 1.7320508;
    p.x = abs(p.x) - halfSide;
    p.y = p.y + halfSide / k;
    if (p.x + k * p.y > 0.0) p = vec2(p.x - k * p.y, -k * p.x - p.y) / 2.0;
    p.x -= clamp(p.x, -2.0 * halfSide, 0.0);
    return -length(p) * sign(p.y);
}
void main() {
    float kind = v_shape.w;
    float coverage = 1.0;
    if (kind > 3.5) {
        coverage = texture2D(u_atlas, v_local).a;
    } else if (kind > 0.5) {
        float d;
        if (kind < 1.5) {
            vec2 q = vec2(max(abs(v_local.x) - v_shape.x, 0.0), v_local.y);
            d = length(q) - v_shape.y;
        } else if (kind < 2.5) {
            vec2 q = abs(v_local) - v_shape.xy;
            d = length(max(q, 0.0)) + min(max(q.x, q.y), 0.0);
        } else {
            d = triangleDistance(v_local, v_shape.x);
        }
        if (v_shape.z >= 0.0) d = abs(d) - v_shape.z;
        coverage = clamp(0.5 - d, 0.0, 1.0);
    }
    gl_FragColor = vec4(v_color.rgb, v_color.a * coverage);
}
)";

unsigned compile(GLenum type, const char* source) {
    const GLuint shader = glCreateShader(type);
    glShaderSource(shader, 1, &source, nullptr);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (ok != GL_TRUE) {
        char log[2048] = {};
        glGetShaderInfoLog(shader, sizeof log, nullptr, log);
        glDeleteShader(shader);
        throw RenderError(std::string("renderer shader does not compile: ") + log);
    }
    return shader;
}

}  // namespace

ShapeShader::ShapeShader() {
    const GLuint vertexShader = compile(GL_VERTEX_SHADER, kVertexSource);
    const GLuint fragmentShader = compile(GL_FRAGMENT_SHADER, kFragmentSource);
    program_ = glCreateProgram();
    glAttachShader(program_, vertexShader);
    glAttachShader(program_, fragmentShader);
    glLinkProgram(program_);
    glDeleteShader(vertexShader);
    glDeleteShader(fragmentShader);
    GLint ok = GL_FALSE;
    glGetProgramiv(program_, GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE) {
        char log[2048] = {};
        glGetProgramInfoLog(program_, sizeof log, nullptr, log);
        throw RenderError(std::string("renderer shader does not link: ") + log);
    }
    viewportUniform_ = glGetUniformLocation(program_, "u_viewport");
    atlasUniform_ = glGetUniformLocation(program_, "u_atlas");
    positionAttribute_ = glGetAttribLocation(program_, "a_position");
    colorAttribute_ = glGetAttribLocation(program_, "a_color");
    localAttribute_ = glGetAttribLocation(program_, "a_local");
    shapeAttribute_ = glGetAttribLocation(program_, "a_shape");
    glGenBuffers(1, &buffer_);
}

ShapeShader::~ShapeShader() {
    glDeleteBuffers(1, &buffer_);
    glDeleteProgram(program_);
}

void ShapeShader::draw(const std::vector<Vertex>& vertices, int width, int height, unsigned atlasTexture) {
    if (vertices.empty()) return;
    glUseProgram(program_);
    glUniform2f(viewportUniform_, static_cast<float>(width), static_cast<float>(height));
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, atlasTexture);
    glUniform1i(atlasUniform_, 0);

    glBindBuffer(GL_ARRAY_BUFFER, buffer_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(Vertex)),
                 vertices.data(), GL_STREAM_DRAW);
    const auto at = [](size_t offset) { return reinterpret_cast<const void*>(offset); };
    glEnableVertexAttribArray(positionAttribute_);
    glVertexAttribPointer(positionAttribute_, 2, GL_FLOAT, GL_FALSE, sizeof(Vertex), at(offsetof(Vertex, x)));
    glEnableVertexAttribArray(colorAttribute_);
    glVertexAttribPointer(colorAttribute_, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(Vertex), at(offsetof(Vertex, rgba)));
    glEnableVertexAttribArray(localAttribute_);
    glVertexAttribPointer(localAttribute_, 2, GL_FLOAT, GL_FALSE, sizeof(Vertex), at(offsetof(Vertex, localX)));
    glEnableVertexAttribArray(shapeAttribute_);
    glVertexAttribPointer(shapeAttribute_, 4, GL_FLOAT, GL_FALSE, sizeof(Vertex), at(offsetof(Vertex, sizeA)));

    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices.size()));

    glDisableVertexAttribArray(positionAttribute_);
    glDisableVertexAttribArray(colorAttribute_);
    glDisableVertexAttribArray(localAttribute_);
    glDisableVertexAttribArray(shapeAttribute_);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
}

}  // namespace hopperlab::render
