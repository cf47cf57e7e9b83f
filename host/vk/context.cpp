#include "context.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <cstring>
#include <sstream>

#include "check.h"

namespace curtain::vk {

namespace {

const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

const char* typeName(VkPhysicalDeviceType t) {
  switch (t) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return "discrete GPU";
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return "integrated GPU";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return "virtual GPU";
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return "CPU";
    default: return "other";
  }
}

int typeRank(VkPhysicalDeviceType t) {
  switch (t) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 0;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 1;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return 3;
    default: return 4;
  }
}

bool layerAvailable(const char* name) {
  uint32_t n = 0;
  vkEnumerateInstanceLayerProperties(&n, nullptr);
  std::vector<VkLayerProperties> layers(n);
  vkEnumerateInstanceLayerProperties(&n, layers.data());
  return std::any_of(layers.begin(), layers.end(),
                     [&](const VkLayerProperties& l) { return std::strcmp(l.layerName, name) == 0; });
}

}  // namespace

std::string describeDevices(const std::vector<DeviceReport>& reports) {
  std::ostringstream s;
  for (size_t i = 0; i < reports.size(); ++i) {
    const DeviceReport& r = reports[i];
    s << "  [" << i << "] " << r.name << " (" << r.type << "): "
      << (r.accepted ? "suitable" : "rejected: " + r.reason) << "\n";
  }
  if (reports.empty()) s << "  (no Vulkan devices; install mesa-vulkan-drivers for lavapipe)\n";
  return s.str();
}

VkBool32 Context::onMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                            VkDebugUtilsMessageTypeFlagsEXT,
                            const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
  if (severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT) {
    auto* self = static_cast<Context*>(user);
    self->validationMessages_.fetch_add(1);
    std::fprintf(stderr, "[vulkan validation] %s\n", data->pMessage);
  }
  return VK_FALSE;
}

namespace {

bool validationRequested(const ContextOptions& options) {
  const char* env = std::getenv("CURTAIN_VALIDATION");
  return options.validation || (env && std::string(env) == "1");
}

// Warnings and errors of every message type go to Context::onMessage.
VkDebugUtilsMessengerCreateInfoEXT messengerInfoFor(void* context, PFN_vkDebugUtilsMessengerCallbackEXT callback) {
  VkDebugUtilsMessengerCreateInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  info.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                         VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  info.pfnUserCallback = callback;
  info.pUserData = context;
  return info;
}

std::vector<VkQueueFamilyProperties> queueFamilies(VkPhysicalDevice device) {
  uint32_t n = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(device, &n, nullptr);
  std::vector<VkQueueFamilyProperties> families(n);
  vkGetPhysicalDeviceQueueFamilyProperties(device, &n, families.data());
  return families;
}

// The first compute queue family (that can present to `surface`, when there is one), or UINT32_MAX.
uint32_t computeQueueFamily(VkPhysicalDevice device, VkSurfaceKHR surface) {
  const std::vector<VkQueueFamilyProperties> families = queueFamilies(device);
  for (uint32_t q = 0; q < families.size(); ++q) {
    if (!(families[q].queueFlags & VK_QUEUE_COMPUTE_BIT)) continue;
    if (surface) {
      VkBool32 present = VK_FALSE;
      vkGetPhysicalDeviceSurfaceSupportKHR(device, q, surface, &present);
      if (!present) continue;
    }
    return q;
  }
  return UINT32_MAX;
}

// The last of `wanted` that `device` lacks; empty when it has them all.
std::string missingDeviceExtension(VkPhysicalDevice device, const std::vector<const char*>& wanted) {
  uint32_t n = 0;
  vkEnumerateDeviceExtensionProperties(device, nullptr, &n, nullptr);
  std::vector<VkExtensionProperties> exts(n);
  vkEnumerateDeviceExtensionProperties(device, nullptr, &n, exts.data());
  std::string missing;
  for (const char* want : wanted) {
    const bool found = std::any_of(exts.begin(), exts.end(), [&](const VkExtensionProperties& e) {
      return std::strcmp(e.extensionName, want) == 0;
    });
    if (!found) missing = want;
  }
  return missing;
}

// Whether --device (an index, or part of the name in any case) selects device `index`.
bool selectedByUser(const std::string& choice, size_t index, const char* deviceName) {
  if (choice.empty()) return true;
  const bool numeric = std::all_of(choice.begin(), choice.end(),
                                   [](unsigned char c) { return std::isdigit(c); });
  return numeric ? std::to_string(index) == choice
                 : lower(deviceName).find(lower(choice)) != std::string::npos;
}

// A device the renderer can use: its index, compute queue family and preference (typeRank).
struct Candidate {
  size_t index;
  uint32_t family;
  int rank;
};

// Whether device `index` is usable and chosen, and if not why (Vulkan 1.2, scalar block layout, a
// compute queue, the extensions, --device), in that order.
DeviceReport examineDevice(VkPhysicalDevice device, size_t index, const ContextOptions& options,
                           VkSurfaceKHR surface, uint32_t& family) {
  VkPhysicalDeviceProperties p;
  vkGetPhysicalDeviceProperties(device, &p);
  DeviceReport report{p.deviceName, typeName(p.deviceType), false, ""};
  VkPhysicalDeviceVulkan12Features f12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
  VkPhysicalDeviceFeatures2 f2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
  f2.pNext = &f12;
  if (p.apiVersion >= VK_API_VERSION_1_2) vkGetPhysicalDeviceFeatures2(device, &f2);
  family = computeQueueFamily(device, surface);
  const std::string missingExt = missingDeviceExtension(device, options.deviceExtensions);

  if (p.apiVersion < VK_API_VERSION_1_2) {
    report.reason = "Vulkan " + std::to_string(VK_API_VERSION_MAJOR(p.apiVersion)) + "." +
                    std::to_string(VK_API_VERSION_MINOR(p.apiVersion)) + " < 1.2";
  } else if (!f12.scalarBlockLayout) {
    report.reason = "no scalarBlockLayout feature";
  } else if (family == UINT32_MAX) {
    report.reason = surface ? "no compute queue that can present to the window" : "no compute queue";
  } else if (!missingExt.empty()) {
    report.reason = "missing device extension " + missingExt;
  } else {
    report.accepted = true;
  }
  // The user's choice narrows the candidates; a named device that is unsuitable says why.
  if (report.accepted && !selectedByUser(options.device, index, p.deviceName)) {
    report.accepted = false;
    report.reason = "not selected by --device " + options.device;
  }
  return report;
}

}  // namespace

Result<std::unique_ptr<Context>> Context::create(const ContextOptions& options) {
  std::unique_ptr<Context> ctx(new Context());
  CURTAIN_TRY(ctx->createInstance(options, validationRequested(options)));
  if (options.createSurface) {
    ctx->surface_ = options.createSurface(ctx->instance_);
    if (ctx->surface_ == VK_NULL_HANDLE) return Error{"Vulkan: cannot create a window surface"};
  }
  CURTAIN_TRY(ctx->choosePhysicalDevice(options));
  CURTAIN_TRY(ctx->createDevice(options));
  ctx->createCommandObjects();
  return ctx;
}

Status Context::createInstance(const ContextOptions& options, bool validation) {
  std::vector<const char*> layers;
  std::vector<const char*> extensions = options.instanceExtensions;
  if (validation) {
    if (!layerAvailable(kValidationLayer)) {
      return Error{std::string("Vulkan: validation was requested but ") + kValidationLayer +
                   " is not installed (apt-get install vulkan-validationlayers)"};
    }
    layers.push_back(kValidationLayer);
    extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  }
  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "curtain";
  app.apiVersion = VK_API_VERSION_1_2;
  const VkDebugUtilsMessengerCreateInfoEXT messengerInfo = messengerInfoFor(this, &Context::onMessage);

  VkInstanceCreateInfo ici{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  ici.pApplicationInfo = &app;
  ici.enabledLayerCount = uint32_t(layers.size());
  ici.ppEnabledLayerNames = layers.data();
  ici.enabledExtensionCount = uint32_t(extensions.size());
  ici.ppEnabledExtensionNames = extensions.data();
  if (validation) ici.pNext = &messengerInfo;  // also reports instance creation itself
  const VkResult r = vkCreateInstance(&ici, nullptr, &instance_);
  if (r != VK_SUCCESS) {
    return Error{std::string("Vulkan: cannot create an instance (") + resultName(r) +
                 "); is a Vulkan loader installed (libvulkan1) and a driver (mesa-vulkan-drivers)?"};
  }
  if (validation) {
    auto createMessenger = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
    VK_CHECK(createMessenger(instance_, &messengerInfo, nullptr, &messenger_));
  }
  return {};
}

Status Context::choosePhysicalDevice(const ContextOptions& options) {
  uint32_t count = 0;
  vkEnumeratePhysicalDevices(instance_, &count, nullptr);
  std::vector<VkPhysicalDevice> devices(count);
  vkEnumeratePhysicalDevices(instance_, &count, devices.data());

  std::vector<Candidate> suitable;
  for (size_t i = 0; i < devices.size(); ++i) {
    uint32_t family = UINT32_MAX;
    DeviceReport report = examineDevice(devices[i], i, options, surface_, family);
    if (report.accepted) {
      VkPhysicalDeviceProperties p;
      vkGetPhysicalDeviceProperties(devices[i], &p);
      suitable.push_back({i, family, typeRank(p.deviceType)});
    }
    reports_.push_back(std::move(report));
  }
  if (suitable.empty()) {
    return Error{"Vulkan: no suitable device" +
                 (options.device.empty() ? std::string() : " matches --device " + options.device) +
                 ":\n" + describeDevices(reports_)};
  }
  std::stable_sort(suitable.begin(), suitable.end(),
                   [](const Candidate& a, const Candidate& b) { return a.rank < b.rank; });
  physical_ = devices[suitable[0].index];
  queueFamily_ = suitable[0].family;
  vkGetPhysicalDeviceProperties(physical_, &properties_);
  vkGetPhysicalDeviceMemoryProperties(physical_, &memory_);
  if (queueFamilies(physical_)[queueFamily_].timestampValidBits > 0) {
    timestampPeriodNs_ = properties_.limits.timestampPeriod;
  }
  return {};
}

Status Context::createDevice(const ContextOptions& options) {
  float priority = 1.0f;
  VkDeviceQueueCreateInfo qci{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  qci.queueFamilyIndex = queueFamily_;
  qci.queueCount = 1;
  qci.pQueuePriorities = &priority;
  VkPhysicalDeviceVulkan12Features enable12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
  enable12.scalarBlockLayout = VK_TRUE;
  VkDeviceCreateInfo dci{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  dci.pNext = &enable12;
  dci.queueCreateInfoCount = 1;
  dci.pQueueCreateInfos = &qci;
  dci.enabledExtensionCount = uint32_t(options.deviceExtensions.size());
  dci.ppEnabledExtensionNames = options.deviceExtensions.data();
  const VkResult r = vkCreateDevice(physical_, &dci, nullptr, &device_);
  if (r != VK_SUCCESS) {
    return Error{std::string("Vulkan: cannot create a device on ") + properties_.deviceName + " (" +
                 resultName(r) + ")"};
  }
  vkGetDeviceQueue(device_, queueFamily_, 0, &queue_);
  return {};
}

void Context::createCommandObjects() {
  VkCommandPoolCreateInfo pci{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pci.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pci.queueFamilyIndex = queueFamily_;
  VK_CHECK(vkCreateCommandPool(device_, &pci, nullptr, &commandPool_));
  VkFenceCreateInfo fci{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VK_CHECK(vkCreateFence(device_, &fci, nullptr, &fence_));
  VkPipelineCacheCreateInfo pcci{VK_STRUCTURE_TYPE_PIPELINE_CACHE_CREATE_INFO};
  VK_CHECK(vkCreatePipelineCache(device_, &pcci, nullptr, &pipelineCache_));
}

Context::~Context() {
  if (device_) {
    vkDeviceWaitIdle(device_);
    for (auto& [key, k] : compiledKernels_) {
      vkDestroyPipeline(device_, k.pipeline, nullptr);
      vkDestroyPipelineLayout(device_, k.layout, nullptr);
      vkDestroyDescriptorSetLayout(device_, k.setLayout, nullptr);
      vkDestroyShaderModule(device_, k.module, nullptr);
    }
    vkDestroyFence(device_, fence_, nullptr);
    vkDestroyPipelineCache(device_, pipelineCache_, nullptr);
    vkDestroyCommandPool(device_, commandPool_, nullptr);
    vkDestroyDevice(device_, nullptr);
  }
  if (surface_) vkDestroySurfaceKHR(instance_, surface_, nullptr);
  if (messenger_) {
    auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
    destroy(instance_, messenger_, nullptr);
  }
  if (instance_) vkDestroyInstance(instance_, nullptr);
}

void Context::submitAndWait(const std::function<void(VkCommandBuffer)>& record) {
  VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  ai.commandPool = commandPool_;
  ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  ai.commandBufferCount = 1;
  VkCommandBuffer cmd;
  VK_CHECK(vkAllocateCommandBuffers(device_, &ai, &cmd));
  VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  VK_CHECK(vkBeginCommandBuffer(cmd, &bi));
  record(cmd);
  VK_CHECK(vkEndCommandBuffer(cmd));
  VkSubmitInfo si{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  si.commandBufferCount = 1;
  si.pCommandBuffers = &cmd;
  VK_CHECK(vkQueueSubmit(queue_, 1, &si, fence_));
  VK_CHECK(vkWaitForFences(device_, 1, &fence_, VK_TRUE, UINT64_MAX));
  VK_CHECK(vkResetFences(device_, 1, &fence_));
  vkFreeCommandBuffers(device_, commandPool_, 1, &cmd);
}

uint32_t Context::findMemoryType(uint32_t typeBits, VkMemoryPropertyFlags required,
                                 VkMemoryPropertyFlags preferred) const {
  for (int pass = 0; pass < 2; ++pass) {
    VkMemoryPropertyFlags want = pass == 0 ? (required | preferred) : required;
    for (uint32_t i = 0; i < memory_.memoryTypeCount; ++i) {
      if ((typeBits & (1u << i)) && (memory_.memoryTypes[i].propertyFlags & want) == want) return i;
    }
  }
  return UINT32_MAX;
}

}  // namespace curtain::vk
